// A polyline path: the law accelerates from rest, constant to 8, a deceleration the verifier warns about; blue follows 3 frames behind.
scene "walk" { number 2; start 1; fps 25; width 320 }
material red { color (1, 0, 0) }
model ball {
  primitive b = sphere { scale 0.5 }
  display b made_of red
}
cast chief = ball { at (0, 0.5, 0); cue 3 }
cast blue = ball
track floor = polyline (0, 0) (10, 0) (10, 10)
path chief on floor {
  accelerate 5 frames for 2
  constant to 8
  decelerate 4 frames to end
}
path blue follows chief lag 3 frames
camera main { at (0, 3, -12); lens 45deg }
shots { main 1..12 }
