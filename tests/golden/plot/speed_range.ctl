// args: --object leader --param speed --frames 3-9 -o -
// Speed (distance per frame) over part of the scene: the frame range clips the graph.
scene "ramp" { number 6; start 1; end 12; width 160 }
material grey { color (0.5, 0.5, 0.5) }
model ball {
  primitive b = sphere { scale 0.5 }
  display b made_of grey
}
cast leader = ball
track lane = polyline (0, 0) (0, 10)
path leader on lane {
  accelerate 6 frames for 3
  constant 4 frames
}
