// Two things with the same name (a note points at the first).
scene "t" { start 1; end 100 }
material red { color (1, 0, 0) }
model robot {
  primitive body = sphere { scale 0.5 }
  display body made_of red
}
camera main { at (0, 2, -10) }
light main = point { at (0, 10, 0) }
