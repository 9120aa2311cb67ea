// §3.6.2: a stationary object asked to decelerate is impossible.
scene "halt" { start 1 }
material grey { color (0.5, 0.5, 0.5) }
model box {
  primitive c = cube
  display c made_of grey
}
cast toy = box
track line = polyline (0, 0) (10, 0)
path toy on line {
  decelerate 5 frames for 2
}
