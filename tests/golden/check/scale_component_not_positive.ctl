// A primitive with a negative scale component.
scene "t" { start 1; end 100 }
material red { color (1, 0, 0) }
model robot {
  primitive body = sphere { scale (1, -1, 1) }
  display body made_of red
}
