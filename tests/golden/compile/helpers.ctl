// The helpers (§5.3, §6.3.1): a force 5 wind moves the kite (mass 25) but not the rock
// (mass 40) until a force 8 gust; the toy staggers about x; the hopper winds up before it
// dashes off, stretching as it goes, and runs into the toy (a collision warning); the
// camera shakes.
scene "gusty" { start 1; end 12 }
material red { color (1, 0, 0) }
model ball {
  primitive b = sphere { scale 0.5 }
  display b made_of red
}
cast kite = ball { mass 25 }
cast rock = ball { at (3, 0, 0); mass 40 }
cast toy = ball { at (6, 0, 4); mass 5000; stagger 3 swings 12deg about x frames 2..10 }
cast hopper = ball {
  at (6, 0, 0)
  mass 5000
  anticipate 0.5 frames 1..4
  squash 1.5 frames 5..8
  squash 1 frames 9..12
}
track dash = polyline (6, 0) (6, 10)
path hopper on dash from frame 4 {
  accelerate 8 frames for 6
}
camera main {
  at (0, 2, -10)
  stagger view 2 swings 2deg frames 8..12
}
wind force 5 from 90deg
wind force 8 from 0deg ramp 4 frames frames 6..9
collisions warn
shots { main 1..12 }
