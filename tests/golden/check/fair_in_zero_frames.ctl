// A fairing of 0 frames: durations are at least one frame.
scene "t" { start 1; end 100 }
material red { color (1, 0, 0) }
model ball {
  primitive b = sphere {}
  display b made_of red
}
cast chief = ball {}
track lane = polyline (0, 0) (40, 0)
path chief on lane { fair 20 frames for 10 in 0 frames }
