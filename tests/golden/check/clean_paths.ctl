// Clean: circle track, mass facility, a follower, nowarn and shots.
scene "t" { start 1; end 100; fps 25 }
material red { color (1, 0, 0) }
model robot {
  primitive body = sphere { scale 0.5 }
  display body made_of red
}
cast chief = robot {
  mass 40
  cycle walk = robot robot
  cycle run = robot
  pose run frames 50..60
}
cast blue = robot { mass 20 }
track ring = circle center (0, 0) radius 5 start 90deg anticlockwise
path chief on ring {
  mass method b distance 2 in 10 frames
  accelerate 12 frames
  constant 20 frames nowarn sudden_halt
  decelerate 10 frames
}
path blue follows chief lag 1 s
camera main {
  at (0, 3, -12)
  lens 45deg
  heading track chief frames 1..100
}
shots { main 1..100 }
