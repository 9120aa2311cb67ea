// A construct that checks but that the planner does not place yet is an error, never ignored.
scene "fair" { start 1; end 20 }
material red { color (1, 0, 0) }
model ball {
  primitive b = sphere { scale 0.5 }
  display b made_of red
}
cast chief = ball
track line = polyline (0, 0) (20, 0)
path chief on line {
  fair 20 frames for 10 in 4 frames out 6 frames
}
