// args: --object chief --frame 28
// `constant … to end` lands on the end of the track: after sixteen whole frames at the
// carried speed (0.475 a frame, the law's last step; 10.100 at frame 27) one shortened step
// of 0.100 takes it to 10.200, the track's length, at frame 28.
scene "land" { start 1; end 30 }
material red { color (1, 0, 0) }
model ball {
  primitive b = sphere { scale 0.5 }
  display b made_of red
}
cast chief = ball
track line = polyline (0, 0) (10.2, 0)
path chief on line {
  accelerate 10 frames for 2.5 method law
  constant to end
}
