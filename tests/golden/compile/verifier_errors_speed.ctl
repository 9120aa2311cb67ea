// The verifier's errors (§3.6.2): a one-frame deceleration beyond the speed, an acceleration shorter than one frame.
scene "verifier errors" { start 1; end 40 }
material grey { color (0.5, 0.5, 0.5) }
model box {
  primitive c = cube
  display c made_of grey
}
cast a = box
cast b = box
track line = polyline (0, 0) (100, 0)
path a on line {
  accelerate 5 frames for 10
  decelerate 1 frame for 9
}
path b on line {
  accelerate 5 frames for 10
  accelerate 3 frames for 1
}
