// tests/cli: a tiny scene every command can run on quickly, with one warning (two shots
// that overlap) for --quiet and colour to act on.
scene "tiny" { start 1; end 6; width 32; set yard }
material grey { color (0.6, 0.6, 0.6) }
model ball {
  primitive b = sphere { scale 0.5 }
  display b made_of grey
}
model floor {
  primitive p = plane
  display p made_of grey
}
set yard { model floor }
cast a = ball { at (0, 0.5, 0) }
track line = polyline (-2, 0) (2, 0)
path a on line {
  accelerate 2 frames for 1
  constant to end
}
camera c { at (0, 2, -8); tilt -10deg }
light key = point { at (-4, 6, -6) }
camera d { at (4, 2, -8) }
shots { c 1..4; d 3..6 }
