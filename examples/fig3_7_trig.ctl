// Fig 3.7: motion planned with the trigonometric functions (§3.4.1). The robot
// (a) accelerates from rest, l(t) = Ls(1 - cos(πt/2)); (b) keeps that speed for 15
// frames; (c) accelerates again: the curve only takes over once it gives more
// distance than carrying on, the speed growing in an arithmetic progression until
// then, so the change-over is smooth; (d) decelerates, l(t) = Ls·sin(πt/2). Look at
// the start of (d), frame 51: the sine curve ignores the speed carried in, so the
// speed drops at once — "the difference is too great for a smooth interchange" (the
// verifier's deceleration_not_smooth warning, silenced here because it is the point).
// Run: ctl compile examples/fig3_7_trig.ctl -o fig3_7.table
// Run: ctl plot examples/fig3_7_trig.ctl --object trig -o fig3_7.svg
// Run: ctl plot examples/fig3_7_trig.ctl --object trig --param speed -o fig3_7_speed.svg
import "stdlib/sets/studio.ctl"
import "stdlib/cast/robot.ctl"

scene "Fig 3.7: the trigonometric functions" { number 37; start 1; end 72; width 320; set studio }

track lane = polyline (0, -8) (0, 9)

cast trig = robot { heading tangent frames 1..72 }
path trig on lane {
  accelerate 20 frames for 2.5 method trig
  constant 15 frames
  accelerate 15 frames for 6 method trig
  decelerate 15 frames for 3 method trig nowarn deceleration_not_smooth
}

// Inside the studio, in the open front corner, looking along the lanes.
camera corner { at (9.5, 5, -9.5); heading -45deg; tilt -18deg; lens 70deg }
shots { corner 1..72 }
