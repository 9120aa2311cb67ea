// Fig 5.1: three ducks of different mass (§5.3.1). The largest is the heaviest (40),
// the middle one 20, the smallest the lightest (10). Each is given the same 40-frame
// walk from rest along its own lane; the mass facility (method B) decides how far it
// gets. After a slow start, where the ducks seem to overcome their inertia, the
// lighter ones draw ahead: each duck covers about half the distance of the one half
// its mass. Look at frame 41: little ~10 units, middle ~5, big ~2.5.
// Run: ctl compile examples/fig5_1_ducks.ctl -o fig5_1.table
// Run: ctl plot examples/fig5_1_ducks.ctl --object little,middle,big -o fig5_1.svg
import "stdlib/sets/studio.ctl"
import "stdlib/cast/ducks.ctl"

scene "Fig 5.1: ducks of different mass" { number 51; start 1; end 50; width 320; set studio }

track lane_little = polyline (-5, -9) (-5, 9.5)
track lane_middle = polyline (0, -9) (0, 9.5)
track lane_big = polyline (5, -9) (5, 9.5)

cast little = duck_small { mass 10 }
cast middle = duck_medium { mass 20 }
cast big = duck_large { mass 40 }

// A unit-mass duck would cover 100 units in 40 frames.
path little on lane_little {
  mass method b distance 100 in 40 frames
  accelerate 40 frames
}
path middle on lane_middle {
  mass method b distance 100 in 40 frames
  accelerate 40 frames
}
path big on lane_big {
  mass method b distance 100 in 40 frames
  accelerate 40 frames
}

camera front { at (0, 8, -20); tilt -20deg; lens 45deg }
shots { front 1..50 }
