// Fig 3.4: defining motion segments (§3.3.1). The robot's path is a track plus an
// ordered list of segments, each starting where the last one ended: first an
// acceleration phase lasting nine frames, then constant speed up to a point picked on
// the track (as many whole frames as fit), then a hold. Look at the frame locations:
// the steps grow for nine frames, then stay equal; the speed graph shows a ramp and a
// flat line, then zero while the robot holds.
// Run: ctl compile examples/fig3_4_motion_segments.ctl -o fig3_4.table
// Run: ctl plot examples/fig3_4_motion_segments.ctl --object robbie --param speed -o fig3_4_speed.svg
// Run: ctl plot examples/fig3_4_motion_segments.ctl --object robbie -o fig3_4_distance.svg
import "stdlib/sets/studio.ctl"
import "stdlib/cast/robot.ctl"

scene "Fig 3.4: motion segments" { number 34; start 1; end 40; width 320; set studio }

track aisle = bspline (-7, -7) (-5, 0) (0, 4) (6, 5)

cast robbie = robot { cycle roll = robot robot_roll_l robot robot_roll_r; heading tangent frames 1..40 }
path robbie on aisle {
  accelerate 9 frames for 2.5
  constant to (0, 4)
  hold 8 frames
}

camera front { at (0, 9, -18); tilt -25deg; lens 45deg }
shots { front 1..40 }
