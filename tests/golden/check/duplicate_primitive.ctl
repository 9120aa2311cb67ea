// Two primitives with the same name in one model.
scene "t" { start 1; end 100 }
material red { color (1, 0, 0) }
model robot {
  primitive body = sphere { scale 0.5 }
  primitive body = cube
  display body made_of red
}
