// args: --object chief --frame 16
// A pose cycle stops while its cast member holds still: it comes to rest at frame 12 (pose 3
// of 3 after eleven frames of motion) and frame 16, in the hold, still shows that pose.
scene "poses" { start 1; end 20 }
material red { color (1, 0, 0) }
model ball {
  primitive b = sphere { scale 0.5 }
  display b made_of red
}
model ball_wide {
  primitive b = sphere { scale (0.6, 0.5, 0.5) }
  display b made_of red
}
model ball_tall {
  primitive b = sphere { scale (0.5, 0.6, 0.5) }
  display b made_of red
}
cast chief = ball { cycle roll = ball ball_wide ball_tall }
track line = polyline (0, 0) (10, 0)
path chief on line {
  accelerate 5 frames for 1
  decelerate 6 frames for 1.2
  hold 9 frames
}
