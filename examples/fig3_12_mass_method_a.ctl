// Fig 3.12: faking mass with the existing curves (§3.5.1, method A). The animator
// gives only the time and each robot's mass; the segment length is k·time/mass, k set
// by the distance a unit-mass object covers in a given time (here 160 units in 30
// frames). Left pair: the trigonometric curve (3.4c); right pair: the law of constant
// acceleration (3.4h). In each pair the second robot is twice as heavy (40 against 20)
// and covers half the distance in the same 30 frames: 4 units against 8.
// Run: ctl compile examples/fig3_12_mass_method_a.ctl -o fig3_12.table
// Run: ctl plot examples/fig3_12_mass_method_a.ctl --object trig_20,trig_40,law_20,law_40 -o fig3_12.svg
import "stdlib/sets/studio.ctl"
import "stdlib/cast/robot.ctl"

scene "Fig 3.12: faking mass, method A" { number 312; start 1; end 45; width 320; set studio }

track lane_1 = polyline (-6, -8) (-6, 9)
track lane_2 = polyline (-2, -8) (-2, 9)
track lane_3 = polyline (2, -8) (2, 9)
track lane_4 = polyline (6, -8) (6, 9)

cast trig_20 = robot { mass 20 }
cast trig_40 = robot { mass 40; scheme red_metal = blue_metal }
cast law_20 = robot { mass 20; scheme red_metal = yellow_metal }
cast law_40 = robot { mass 40; scheme red_metal = green_metal }

path trig_20 on lane_1 {
  mass method a distance 160 in 30 frames
  accelerate 30 frames method trig
}
path trig_40 on lane_2 {
  mass method a distance 160 in 30 frames
  accelerate 30 frames method trig
}
path law_20 on lane_3 {
  mass method a distance 160 in 30 frames
  accelerate 30 frames method law
}
path law_40 on lane_4 {
  mass method a distance 160 in 30 frames
  accelerate 30 frames method law
}

camera front { at (0, 10, -20); tilt -25deg; lens 45deg }
shots { front 1..45 }
