// args: --Werror
// The scene's `sudden_halt` sets the speed above which a hold is a sudden halt (§3.6.1 iv):
// 0.2 units a frame here, so stopping dead from 0.5 is warned (the default, 0.05 of the plan
// height 20 without a set, is 1 unit a frame and would not warn).
scene "halt" { start 1; end 20; sudden_halt 0.2 }
material red { color (1, 0, 0) }
model ball {
  primitive b = sphere { scale 0.5 }
  display b made_of red
}
cast chief = ball
track line = polyline (0, 0) (40, 0)
path chief on line {
  accelerate 10 frames for 2.5 method law
  hold 5 frames
}
