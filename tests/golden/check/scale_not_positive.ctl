// A primitive scaled by 0.
scene "t" { start 1; end 100 }
material red { color (1, 0, 0) }
model robot {
  primitive body = sphere { scale 0 }
  display body made_of red
}
