// args: --object kite --frame 4 --format json
// The read-out as JSON: the kite rides its path, blown by the wind and staggering.
scene "json" { start 1; end 6 }
material red { color (1, 0, 0) }
model ball {
  primitive b = sphere { scale 0.5 }
  display b made_of red
}
cast kite = ball {
  mass 10
  stagger 2 swings 10deg about z frames 2..6
  color red (0, 0, 1) frames 1..6
}
track line = polyline (0, 0) (10, 0)
path kite on line {
  accelerate 5 frames for 2
}
wind force 4 from 0deg
camera main { at (0, 2, -10) }
shots { main 1..6 }
