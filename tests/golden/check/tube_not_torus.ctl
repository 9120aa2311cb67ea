// 'tube' on a primitive that is not a torus.
scene "t" { start 1; end 100 }
material red { color (1, 0, 0) }
model robot {
  primitive body = sphere { tube 0.2 }
  display body made_of red
}
