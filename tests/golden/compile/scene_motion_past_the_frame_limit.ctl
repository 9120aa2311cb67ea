// A scene without `end` lasts as long as its motion: bounded by the same limit.
scene "t" { start 1 }
material grey { color (0.6, 0.6, 0.6) }
model ball {
  primitive b = sphere
  display b made_of grey
}
cast a = ball
track line = polyline (0, 0) (1000, 0)
path a on line {
  constant 300000 frames to end nowarn constant_from_rest
}
