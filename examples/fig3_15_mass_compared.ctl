// Fig 3.15: the two ways of faking mass compared (§3.5.3). Method A (the law of
// constant acceleration, length ∝ time/mass) against method B, the family of
// acceleration curves v = t²/(t² + b) with b = mass × 10^5 (§3.5.2), the scale set so
// that both cover the same distance in the same time. Masses 20 and 40 with each
// method. Look at the start: method B "accelerates more slowly to begin with" (the
// object overcomes its inertia) and so reaches a greater final speed covering the same
// distance; with either method doubling the mass halves the distance. After 30 frames
// of acceleration the robots carry on at constant speed for 15 frames.
// Run: ctl compile examples/fig3_15_mass_compared.ctl -o fig3_15.table
// Run: ctl plot examples/fig3_15_mass_compared.ctl --object a_20,a_40,b_20,b_40 -o fig3_15.svg
// Run: ctl plot examples/fig3_15_mass_compared.ctl --object a_20,b_20 --param speed -o fig3_15_speed.svg
import "stdlib/sets/studio.ctl"
import "stdlib/cast/robot.ctl"

scene "Fig 3.15: method A against method B" { number 315; start 1; end 50; width 320; set studio }

track lane_1 = polyline (-6, -9) (-6, 9.5)
track lane_2 = polyline (-2, -9) (-2, 9.5)
track lane_3 = polyline (2, -9) (2, 9.5)
track lane_4 = polyline (6, -9) (6, 9.5)

cast a_20 = robot { mass 20 }
cast a_40 = robot { mass 40; scheme red_metal = blue_metal }
cast b_20 = robot { mass 20; scheme red_metal = yellow_metal }
cast b_40 = robot { mass 40; scheme red_metal = green_metal }

path a_20 on lane_1 {
  mass method a distance 120 in 30 frames
  accelerate 30 frames method law
  constant 15 frames
}
path a_40 on lane_2 {
  mass method a distance 120 in 30 frames
  accelerate 30 frames method law
  constant 15 frames
}
path b_20 on lane_3 {
  mass method b distance 120 in 30 frames
  accelerate 30 frames
  constant 15 frames
}
path b_40 on lane_4 {
  mass method b distance 120 in 30 frames
  accelerate 30 frames
  constant 15 frames
}

camera front { at (0, 10, -20); tilt -25deg; lens 45deg }
shots { front 1..50 }
