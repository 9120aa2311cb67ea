// "Hit the Show, MAC!", scene 2: the alien landscape (thesis §5.4.1, §5.4.3, Fig 5.10,
// Plate 6, Appendix C). A strange landscape dominated by a huge dome, the degree show.
// Six robots make their way inside in a procession, one path shared with a lag
// (§5.4.3 iv); the yellow robot breaks out of the file and rushes in ahead of the
// others, leaving a gap. Other visitors follow them in: the clown and three ducks (the
// ducks' walk timed by their mass, §5.3.1). The satellite dishes keep turning. There
// is no sign yet of the faulty blue robot; by the time he arrives, wobbling, his head
// askew, the show is over and the others are leaving the dome for home. They do not
// notice him and one of them knocks him over (a tilt key, the crash shaking the
// camera); his head comes off and rolls away (gravity). He tries to get up and fails;
// his head turns towards the camera and looks appealingly at the audience as the scene
// fades out (the lights' fade out). Robots inside the dome are not rendered (cue and
// cut): those who come out again are new cast members. Every path is double framed
// (§5.4.4) except the camera's shake. Six cameras, switched by the shot list. 180
// frames, 7.2 s at 25 fps; with scene 1's 240, the thesis' 420.
// Run: ctl compile examples/hit-the-show/alien.ctl -o alien.table
// Run: ctl plot examples/hit-the-show/alien.ctl --object chief,green,orange,purple,white,rusher -o alien_procession.svg
// Run: ctl plot examples/hit-the-show/alien.ctl --object sun,glow --param intensity -o alien_fade.svg
import "stdlib/sets/alien_landscape.ctl"
import "stdlib/cast/robot.ctl"
import "stdlib/cast/clown.ctl"
import "stdlib/cast/ducks.ctl"

scene "Hit the Show, MAC! (the dome)" { number 2; start 1; end 180; fps 25; width 384; set alien_landscape }

gravity 20 per s2

// The landscape's own lights, given here so that they can fade out at the end.
light sun = infinite {
  direction (-0.5, -0.8, 0.6)
  color (1, 0.9, 0.75)
  intensity 0.8
  fade out faired frames 170..180
}
light glow = point {
  at (0, 20, -10)
  color (0.7, 0.6, 1)
  intensity 0.4
  fade out faired frames 170..180
}

// ---------------------------------------------------------------- the procession in
track avenue = bspline (-26, -16) (-14, -7) (-5, 4) (0, 12) (0, 18) (0, 25)
track dash = bspline (-26, -16) (-16, -12) (-4, -2) (2, 10) (0, 18) (-4, 27)

cast chief = robot { cycle roll = robot robot_roll_l robot robot_roll_r; heading tangent frames 1..180; cut 77 }
cast green = robot {
  scheme red_metal = green_metal
  cycle roll = robot robot_roll_l robot robot_roll_r
  heading tangent frames 1..180
  cue 9
  cut 84
}
cast rusher = robot {
  scheme red_metal = yellow_metal
  cycle roll = robot robot_roll_l robot robot_roll_r
  heading tangent frames 1..180
  cue 17
  cut 60
}
cast orange = robot {
  scheme red_metal = orange_metal
  cycle roll = robot robot_roll_l robot robot_roll_r
  heading tangent frames 1..180
  cue 23
  cut 98
}
cast purple = robot {
  scheme red_metal = purple_metal
  cycle roll = robot robot_roll_l robot robot_roll_r
  heading tangent frames 1..180
  cue 30
  cut 105
}
cast white = robot {
  scheme red_metal = white_metal
  cycle roll = robot robot_roll_l robot robot_roll_r
  heading tangent frames 1..180
  cue 37
  cut 112
}

path chief on avenue {
  double_framing
  accelerate 12 frames for 4.5
  constant to (0, 20)
  decelerate 8 frames to end
}
path green follows chief lag 7 frames
path orange follows green lag 14 frames
path purple follows orange lag 7 frames
path white follows purple lag 7 frames
// The yellow robot starts in line behind green, then breaks out by a shorter way and
// is inside first.
path rusher on dash from frame 17 {
  double_framing
  accelerate 8 frames for 6
  constant to (0, 18)
  decelerate 10 frames to end
}

// ---------------------------------------------------------------- other visitors
track clown_walk = bspline (12, -8) (6, 2) (1.5, 12) (0.8, 20) (4, 27)
cast coco = clown { mass 20; heading tangent frames 58..180; cue 58; cut 127 }
path coco on clown_walk from frame 58 {
  double_framing
  accelerate 10 frames for 3
  constant to (1.2, 21.5)
  decelerate 16 frames to end
}

// Three ducks come to see the show and waddle off toward the dishes, from rest with the
// same effort: the mass facility decides how far each gets, so the big duck lags.
track duck_walk_1 = polyline (-9, 15) (-31, 15)
track duck_walk_2 = polyline (-9, 13.5) (-31, 13.5)
track duck_walk_3 = polyline (-9, 12) (-31, 12)
cast little = duck_small { mass 10; heading -90deg }
cast middle = duck_medium { mass 20; heading -90deg }
cast big = duck_large { mass 40; heading -90deg }
path little on duck_walk_1 from frame 60 { mass method b distance 60 in 40 frames; accelerate 40 frames; constant 30 frames }
path middle on duck_walk_2 from frame 60 { mass method b distance 60 in 40 frames; accelerate 40 frames; constant 30 frames }
path big on duck_walk_3 from frame 60 { mass method b distance 60 in 40 frames; accelerate 40 frames; constant 30 frames }

// ---------------------------------------------------------------- the dishes turn on
cast dish_1 = satellite_dish { at (-22, 0.4, 22); heading 40deg; heading revolve 360deg clockwise frames 1..180 }
cast dish_2 = satellite_dish { at (20, 0.4, 26); heading -30deg; heading revolve 360deg anticlockwise frames 1..180 }
cast dish_3 = satellite_dish { at (-30, 0.4, 4); heading 70deg; heading revolve 540deg clockwise frames 1..180 }

// ---------------------------------------------------------------- the faulty robot
// He comes late along the avenue, wobbling, his head askew, and stops short of the
// door at (-0.4, 9.6) as the others come out.
track late = bspline (-9, -2) (-5, 3) (-0.4, 9.6)
cast blue = torso_active {
  scheme red_metal = blue_metal
  cycle roll = torso_active torso_roll_l torso_active torso_roll_r
  cue 100
  heading tangent frames 100..157
  stagger 4 swings 10deg frames 100..126
  // Knocked over backwards as the chief passes, about the back of his base:
  pivot (0, 0, -0.72)
  tilt 85deg accelerate frames 158..164
  // …he tries to get up, and fails.
  tilt 55deg faired frames 166..170
  tilt 85deg accelerate frames 170..173
}
// Single framed: his wobble is a stagger, and staggers must be quick (§5.4.4).
path blue on late from frame 100 {
  accelerate 8 frames for 2
  constant to (-1.4, 7.6)
  decelerate 8 frames to end
}
cast blue_head = robot_head {
  scheme red_metal = blue_metal
  height 1.5
  tilt 18deg
  heading tangent offset 25deg frames 100..157
  cue 100
  cut 157
}
path blue_head follows blue
// The fall knocks the head off: it flies back and drops to the ground, then turns
// to look at the camera.
track roll_away = polyline (-0.4, 9.6) (-2.4, 7)
cast blue_head_off = robot_head {
  scheme red_metal = blue_metal
  at (0, 1.5, 0)
  heading 59deg
  tilt 18deg
  cue 158
  height 0 gravity frames 159..175
  tilt 0deg faired frames 165..170
  heading point (-5, 3.5) faired frames 173..179
}
path blue_head_off on roll_away from frame 158 { ease 10 frames to end }

// ---------------------------------------------------------------- the show is over
// New cast members for the robots coming out of the dome, single file, for home.
track homeward = bspline (0, 25) (0, 18) (0.6, 12) (3, 6) (12, -4) (24, -14)
cast chief_out = robot { cycle roll = robot robot_roll_l robot robot_roll_r; heading tangent frames 128..180; cue 128 }
cast green_out = robot {
  scheme red_metal = green_metal
  cycle roll = robot robot_roll_l robot robot_roll_r
  heading tangent frames 128..180
  cue 137
}
cast orange_out = robot {
  scheme red_metal = orange_metal
  cycle roll = robot robot_roll_l robot robot_roll_r
  heading tangent frames 128..180
  cue 143
}
// They walk on out of the picture after the scene ends: the cut is meant.
path chief_out on homeward from frame 128 {
  double_framing
  accelerate 10 frames for 3
  constant to end nowarn path_cut_by_scene_end
}
path green_out follows chief_out lag 6 frames
path orange_out follows green_out lag 6 frames

// ---------------------------------------------------------------- cameras
camera vista { at (18, 7, -22); heading point (-2, 18) frames 1..60; tilt -6deg; lens 50deg }
camera door_cam { at (-9, 3, 4); heading point (0, 18) frames 61..99; tilt 2deg; lens 40deg }
camera dish_cam { at (-14, 2, 12); heading point (-22, 22) frames 88..99; tilt 12deg; lens 40deg }
camera late_cam {
  at (-12, 3.5, -4)
  lens 40deg
  tilt -6deg
  heading track blue frames 100..157
  // The crash shakes the ground.
  stagger view 4 swings 2deg frames 164..172
}
camera appeal {
  at (-5, 1.2, 3.5)
  heading point (-2.4, 7) frames 150..180
  tilt -6deg
  zoom 40deg -> 28deg faired frames 173..180
}

shots {
  vista 1..60
  door_cam 61..87
  dish_cam 88..99
  late_cam 100..172
  appeal 173..180
}
