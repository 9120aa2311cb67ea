// A camera rides a cast member's path with no lag (§5.4.3 viii); a head rides its body (§5.4.3 vi).
scene "ride" { start 1; end 12 }
material grey { color (0.5, 0.5, 0.5) }
model box {
  primitive c = cube
  display c made_of grey
}
cast body = box
cast head = box { at (0, 1.5, 0) }
track line = polyline (0, 0) (10, 0)
path body on line {
  accelerate 6 frames for 2 nowarn acceleration_not_smooth
  constant 5 frames
}
path head follows body lag 0 frames
camera rider { at (0, 3, 0); lens 50deg }
path rider follows body lag 0 frames
