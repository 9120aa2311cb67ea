// args: --object chief --frame 30
// A mass path with constant speed and a hold between its segments: the deceleration after
// the constant carries on along the mass curve, with no mass-enters-moving warning.
scene "mass" { start 1; end 45 }
material red { color (1, 0, 0) }
model ball {
  primitive b = sphere { scale 0.5 }
  display b made_of red
}
cast chief = ball { mass 2 }
track line = polyline (0, 0) (200, 0)
path chief on line {
  mass method b distance 20 in 10 frames
  accelerate 10 frames
  constant 5 frames
  decelerate 10 frames
  hold 5 frames
  accelerate 10 frames
}
