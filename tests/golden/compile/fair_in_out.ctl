// A fairing with different in- and out-fairing (§3.4.2): 4 frames of in-fairing, 10
// steady, 6 of out-fairing, (3.4f) counting all ten fairing frames.
scene "fair" { start 1; end 21 }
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
