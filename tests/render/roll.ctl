// tests/render: a ball rolls along x, past a cube and a ring, in a lit set with fog.
scene "roll" { start 1; width 64; set yard }

material red { color (0.9, 0.1, 0.1); reflection 0.4 }
material grey { color (0.6, 0.6, 0.6) }
material chrome { color (0.9, 0.9, 0.9); mirror 0.6 }

model ball {
  primitive b = sphere { scale 0.5 }
  primitive notch = cube { center (0, 0, -0.5); scale 0.4 }
  display b - notch made_of red
}

model floor {
  primitive p = plane
  display p made_of grey
}

model ring {
  primitive r = torus { rotation (90, 0, 0) deg; tube 0.2 }
  display r made_of chrome
}

set yard {
  model floor
  model ring at (2, 1, 2)
  background (0.3, 0.4, 0.6)
  fog 0.02
}

cast a = ball { at (0, 0.5, 0); pivot (0, 0.5, 0) }
track line = polyline (-4, 0) (4, 0)
path a on line {
  accelerate 3 frames for 1
  constant 3 frames
  decelerate 3 frames for 1
}
camera c { at (0, 2, -8); tilt -10deg }
light key = point { at (-4, 6, -6) }
