// The motion verifier (§3.6) at script level: each warning at the segment that causes it.
scene "verifier" { start 1; end 60 }
material grey { color (0.5, 0.5, 0.5) }
model box {
  primitive c = cube
  display c made_of grey
}
cast a = box
cast b = box
cast c = box
track line = polyline (0, 0) (100, 0)
path a on line {
  constant 10 frames for 5
}
path b on line {
  accelerate 5 frames for 10
  hold 3 frames
}
path c on line {
  accelerate 5 frames for 10
  decelerate 2 frames for 1
}
