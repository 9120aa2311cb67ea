// Fig 5.10, the procession (§5.4.3 iv): the robots arrive at the dome. Five robots
// ride one B-spline path across the alien landscape and in through the dome's door,
// each ten frames behind the one in front (`path … follows … lag`), in single file.
// The chief accelerates, rolls at constant speed and slows to a halt inside the dome.
// There is a gap in the file: the yellow robot, fourth in line, breaks out of the
// procession on a track of its own and rushes into the dome ahead of the others,
// "adding more interest (or appeal) to the action". The robots roll (the pose cycle
// of Fig 5.7) and face where they go (heading tangent). Look at the distance graph:
// the same curve five times, shifted by ten frames; and the yellow robot's own curve,
// late to start and steeper, through the door (z = 18) before the chief.
// Run: ctl compile examples/procession.ctl -o procession.table
// Render: ctl render examples/procession.ctl --frames 1-90x10 -o out/procession.####.png
// Run: ctl plot examples/procession.ctl --object chief,blue,green,purple,white -o procession.svg
// Run: ctl plot examples/procession.ctl --object chief,rusher --param z -o procession_z.svg
import "stdlib/sets/alien_landscape.ctl"
import "stdlib/cast/robot.ctl"

scene "procession" { number 2; start 1; end 100; fps 25; width 320; set alien_landscape }

track avenue = bspline (-14, -16) (-8, -6) (-2, 6) (0, 16) (0, 26) { resolution 12 }
track dash = bspline (-14, -16) (-4, -10) (2, 4) (0, 16) (-4, 27)

cast chief = robot { cycle roll = robot robot_roll_l robot robot_roll_r; heading tangent frames 1..100 }
cast blue = robot {
  scheme red_metal = blue_metal
  cycle roll = robot robot_roll_l robot robot_roll_r
  heading tangent frames 1..100
  cue 11
}
cast green = robot {
  scheme red_metal = green_metal
  cycle roll = robot robot_roll_l robot robot_roll_r
  heading tangent frames 1..100
  cue 21
}
cast rusher = robot {
  scheme red_metal = yellow_metal
  cycle roll = robot robot_roll_l robot robot_roll_r
  heading tangent frames 1..100
  cue 31
}
cast purple = robot {
  scheme red_metal = purple_metal
  cycle roll = robot robot_roll_l robot robot_roll_r
  heading tangent frames 1..100
  cue 41
}
cast white = robot {
  scheme red_metal = white_metal
  cycle roll = robot robot_roll_l robot robot_roll_r
  heading tangent frames 1..100
  cue 51
}

// The line is still filing in when the scene ends: the cut is meant.
path chief on avenue {
  accelerate 15 frames for 4
  constant to 42 nowarn path_cut_by_scene_end
  decelerate 12 frames to end nowarn path_cut_by_scene_end
}
path blue follows chief lag 10 frames
path green follows blue lag 10 frames
path purple follows green lag 20 frames
path white follows purple lag 10 frames

// The rusher takes its place in the file (fourth, frame 31), then dashes for the door
// by a shorter way. Each robot comes into the scene (its cue) when its turn comes, so
// that no two wait on top of each other at the start of the track.
path rusher on dash from frame 31 {
  accelerate 8 frames for 5
  constant to (-1, 21)
  decelerate 8 frames to end
}

camera main { at (14, 6, -14); lens 45deg; heading point (-4, 6) frames 1..100; tilt -10deg }
shots { main 1..100 }
