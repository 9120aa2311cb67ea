// A torus tube radius out of range.
scene "t" { start 1; end 100 }
material red { color (1, 0, 0) }
model ring {
  primitive band = torus { tube 1.5 }
  display band made_of red
}
