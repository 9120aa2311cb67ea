// A set with two lights of the same name.
scene "t" { start 1; end 100 }
material red { color (1, 0, 0) }
model robot {
  primitive body = sphere { scale 0.5 }
  display body made_of red
}
set studio {
  model robot
  light sun = infinite { direction (0, -1, 0) }
  light sun = point { at (0, 10, 0) }
}
