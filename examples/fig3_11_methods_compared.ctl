// Fig 3.11: the methods compared (§3.4.5). Three robots on three parallel lanes are
// given the same four segments as Figs 3.7 and 3.9 — accelerate from rest, constant
// speed, accelerate again, decelerate — planned by the trigonometric functions, the
// law of constant acceleration and an arithmetic progression (§3.4.4). From rest both
// curves are acceptable, though the final speeds differ (the law's is higher); the law
// takes the speed carried in into (c) without help; the arithmetic progression is "not
// really any different" from the law; and every method must fall back on the sine
// curve for (d). All three cover their segments in the same frames. Plot them together.
// Run: ctl compile examples/fig3_11_methods_compared.ctl -o fig3_11.table
// Run: ctl plot examples/fig3_11_methods_compared.ctl --object trig,law,arithmetic -o fig3_11.svg
// Run: ctl plot examples/fig3_11_methods_compared.ctl --object trig,law,arithmetic --param speed -o fig3_11_speed.svg
import "stdlib/sets/studio.ctl"
import "stdlib/cast/robot.ctl"

scene "Fig 3.11: trigonometric functions, law and progression" { number 311; start 1; end 72; width 320; set studio }

track lane_trig = polyline (-4, -8) (-4, 9)
track lane_law = polyline (0, -8) (0, 9)
track lane_arithmetic = polyline (4, -8) (4, 9)

cast trig = robot { heading tangent frames 1..72 }
cast law = robot { scheme red_metal = blue_metal; heading tangent frames 1..72 }
cast arithmetic = robot { scheme red_metal = green_metal; heading tangent frames 1..72 }

path trig on lane_trig {
  accelerate 20 frames for 2.5 method trig
  constant 15 frames
  accelerate 15 frames for 6 method trig
  decelerate 15 frames for 3 method trig nowarn deceleration_not_smooth
}
path law on lane_law {
  accelerate 20 frames for 2.5 method law
  constant 15 frames
  accelerate 15 frames for 6 method law
  decelerate 15 frames for 3 method law nowarn law_rejected deceleration_not_smooth
}
path arithmetic on lane_arithmetic {
  accelerate 20 frames for 2.5 method arithmetic
  constant 15 frames
  accelerate 15 frames for 6 method arithmetic
  decelerate 15 frames for 3 method arithmetic nowarn law_rejected deceleration_not_smooth
}

// Inside the studio, in the open front corner, looking along the lanes.
camera corner { at (9.5, 5, -9.5); heading -45deg; tilt -18deg; lens 70deg }
shots { corner 1..72 }
