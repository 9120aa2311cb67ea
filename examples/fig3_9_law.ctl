// Fig 3.9: the same four motion segments as Fig 3.7, planned with the law of constant
// acceleration s = ut + at²/2 (§3.4.3). The acceleration is solved from the distance,
// the time and the speed carried in, so the robot moves smoothly from (a) accelerating
// from rest into (b) constant speed and (c) accelerating again. For (d) the law would
// have to reverse the robot (its distance-time graph would go through a maximum, Fig
// 3.10): the segment is rejected and the trigonometric curve is used instead (the
// verifier's law_rejected warning, silenced here because it is the point).
// Run: ctl compile examples/fig3_9_law.ctl -o fig3_9.table
// Run: ctl plot examples/fig3_9_law.ctl --object law -o fig3_9.svg
// Run: ctl plot examples/fig3_9_law.ctl --object law --param speed -o fig3_9_speed.svg
import "stdlib/sets/studio.ctl"
import "stdlib/cast/robot.ctl"

scene "Fig 3.9: the law of constant acceleration" { number 39; start 1; end 72; width 320; set studio }

track lane = polyline (0, -8) (0, 9)

cast law = robot { heading tangent frames 1..72 }
path law on lane {
  accelerate 20 frames for 2.5 method law
  constant 15 frames
  accelerate 15 frames for 6 method law
  decelerate 15 frames for 3 method law nowarn law_rejected deceleration_not_smooth
}

// Inside the studio, in the open front corner, looking along the lanes.
camera corner { at (9.5, 5, -9.5); heading -45deg; tilt -18deg; lens 70deg }
shots { corner 1..72 }
