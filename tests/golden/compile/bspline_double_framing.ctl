// A closed B-spline track walked at constant speed after accelerating, on alternate frames (§5.4.4).
scene "loop" { number 3; start 1; end 30; width 160 }
material grey { color (0.5, 0.5, 0.5) }
model box {
  primitive c = cube { scale 0.5 }
  display c made_of grey
}
cast toy = box { mass 10 }
track ring = bspline (0, 0) (4, 0) (4, 4) (0, 4) closed { resolution 8 }
path toy on ring {
  double_framing
  accelerate 6 frames for 1.5
  constant 10 frames
  hold 4 frames
}
