// "Hit the Show, MAC!", scene 1: the robots' room (thesis §5.4.1, §5.4.3, Appendix C).
// A dimly lit room; seven dustbin-like robots, each painted a different colour, rest
// dormant on the floor. The alarm clock above the window starts to flash (light
// intensity keys, and its bell's lamp colour) and rouses them: their heads rise out of
// their bodies and their wheels come out (faired height keys and the wake pose cycle),
// and their eyes light up from black to white (colour keys) (§5.4.3 i). The chief
// inspects his subordinates, his head turning to each (heading track); the last, the
// blue robot, topples over under his gaze and crashes to the floor (a tilt key) while
// his head flies off and falls under gravity; the ground shakes (a camera stagger,
// §5.4.3 v). The chief shakes his head in dismay (a stagger about the head's y axis)
// and turns to the television monitor, which comes on with an advert for the degree
// show (the screen's pose cycle and colour key). The chief leads the others out; the
// blue robot gets up, his head dislocated, and follows erratically (a stagger as he
// rolls). Heads and bodies are separate cast members, the head riding its body's path
// with no lag (§5.4.3 vi). Every path is double framed (§5.4.4); the camera shake is
// not. Six cameras, switched by the shot list. 240 frames, 9.6 s at 25 fps.
// Run: ctl compile examples/hit-the-show/room.ctl -o room.table
// Run: ctl plot examples/hit-the-show/room.ctl --object alarm --param intensity --frames 1-70 -o room_alarm.svg
// Run: ctl plot examples/hit-the-show/room.ctl --object chief_head,green_head,blue_head --param height --frames 1-200 -o room_heads.svg
// Run: ctl plot examples/hit-the-show/room.ctl --object blue --param tilt -o room_blue_tilt.svg
import "stdlib/sets/robot_room.ctl"
import "stdlib/cast/robot.ctl"

scene "Hit the Show, MAC! (the room)" { number 1; start 1; end 240; fps 25; width 384; set robot_room }

// One unit is about half a metre: the earth's gravity.
gravity 20 per s2

// The room's own lights, dim, and the alarm's flash (a script light replaces the set's
// default lighting, so the room's lights are given here too).
light ceiling = point { at (0, 7, 1); intensity 0.3 }
light moonlight = infinite { direction (0.2, -0.6, -1); color (0.7, 0.75, 1); intensity 0.25 }
light alarm = point {
  at (0, 6.3, 11)
  color (1, 0.85, 0.5)
  intensity 0
  intensity 0 -> 1 linear frames 20..21
  intensity 0 linear frames 21..24
  intensity 0 -> 1 linear frames 26..27
  intensity 0 linear frames 27..30
  intensity 0 -> 1 linear frames 32..33
  intensity 0 linear frames 33..36
  intensity 0 -> 1 linear frames 38..39
  intensity 0 linear frames 39..42
  intensity 0 -> 1 linear frames 44..45
  intensity 0 linear frames 45..48
  intensity 0 -> 1 linear frames 50..51
  intensity 0 linear frames 51..54
}
// The renderer has no self-lit materials: a light in front of the monitor makes its
// screen glow while the advert is on.
light screen_light = point {
  at (9.8, 4, 3)
  color (0.6, 1, 0.8)
  intensity 0
  intensity 0.6 faired frames 181..186
  fade out frames 205..207
}

// The alarm clock's bell flashes with the light.
cast bell = room_alarm_bell {
  at (0, 0, 11.7)
  color lamp (0.3, 0.3, 0.2) frame 1
  color lamp (1, 1, 0.5) linear frames 20..21
  color lamp (0.3, 0.3, 0.2) linear frames 21..24
  color lamp (1, 1, 0.5) linear frames 26..27
  color lamp (0.3, 0.3, 0.2) linear frames 27..30
  color lamp (1, 1, 0.5) linear frames 32..33
  color lamp (0.3, 0.3, 0.2) linear frames 33..36
  color lamp (1, 1, 0.5) linear frames 38..39
  color lamp (0.3, 0.3, 0.2) linear frames 39..42
  color lamp (1, 1, 0.5) linear frames 44..45
  color lamp (0.3, 0.3, 0.2) linear frames 45..48
  color lamp (1, 1, 0.5) linear frames 50..51
  color lamp (0.3, 0.3, 0.2) linear frames 51..54
}

// The monitor's screen: dark until the advert (frames 181..205) comes on.
cast monitor = room_monitor_off {
  at (11.1, 0, 3)
  heading 90deg
  cycle off = room_monitor_off
  cycle advert = room_advert_1 room_advert_1 room_advert_1 room_advert_2 room_advert_2 room_advert_2 room_advert_3 room_advert_3 room_advert_3
  color screen_glow (0, 0, 0) frame 1
  color screen_glow (0.6, 1, 0.8) faired frames 181..186
  pose advert frames 181..205
}

// The robots. Each torso wakes (wheels out, body up) over eight frames, then rolls;
// each head rises from 0.9 (sunk into the dormant body) to 1.5 (on top of it) with the
// faired curve, (1 - cos πt)/2, while its eyes turn from black to white.
cast chief = torso_dormant {
  at (-3, 0, 1)
  heading 0deg
  cycle rest = torso_dormant
  cycle wake = torso_dormant torso_dormant torso_wake_1 torso_wake_1 torso_wake_2 torso_wake_2 torso_active torso_active
  cycle roll = torso_active torso_roll_l torso_active torso_roll_r
  pose wake frames 36..43
  pose roll frames 44..240
  heading -69deg faired frames 64..75
  heading tangent frames 76..240
}
cast chief_head = robot_head {
  at (-3, 0.9, 1)
  heading 0deg
  height 1.5 faired frames 36..44
  color cornea (0, 0, 0) frame 1
  color cornea (1, 1, 1) faired frames 38..50
  heading track green frames 76..96
  heading track yellow frames 97..107
  heading track orange frames 108..118
  heading track purple frames 119..129
  heading track white frames 130..140
  heading track blue frames 141..157
  // Dismay: he shakes his head, then turns to the monitor.
  stagger 3 swings 35deg about y frames 158..172
  heading point (11, 3) faired frames 173..180
  heading tangent frames 206..240
}
path chief_head follows chief

cast green = torso_dormant {
  at (-7.5, 0, 6)
  heading 180deg
  scheme red_metal = green_metal
  cycle rest = torso_dormant
  cycle wake = torso_dormant torso_dormant torso_wake_1 torso_wake_1 torso_wake_2 torso_wake_2 torso_active torso_active
  cycle roll = torso_active torso_roll_l torso_active torso_roll_r
  pose wake frames 38..45
  pose roll frames 46..240
  heading tangent frames 205..240
}
cast green_head = robot_head {
  at (-7.5, 0.9, 6)
  heading 180deg
  scheme red_metal = green_metal
  height 1.5 faired frames 38..46
  color cornea (0, 0, 0) frame 1
  color cornea (1, 1, 1) faired frames 40..52
  heading tangent frames 205..240
}

cast yellow = torso_dormant {
  at (-4.5, 0, 6)
  heading 180deg
  scheme red_metal = yellow_metal
  cycle rest = torso_dormant
  cycle wake = torso_dormant torso_dormant torso_wake_1 torso_wake_1 torso_wake_2 torso_wake_2 torso_active torso_active
  cycle roll = torso_active torso_roll_l torso_active torso_roll_r
  pose wake frames 40..47
  pose roll frames 48..240
  heading tangent frames 205..240
}
cast yellow_head = robot_head {
  at (-4.5, 0.9, 6)
  heading 180deg
  scheme red_metal = yellow_metal
  height 1.5 faired frames 40..48
  color cornea (0, 0, 0) frame 1
  color cornea (1, 1, 1) faired frames 42..54
  heading tangent frames 205..240
}

cast orange = torso_dormant {
  at (-1.5, 0, 6)
  heading 180deg
  scheme red_metal = orange_metal
  cycle rest = torso_dormant
  cycle wake = torso_dormant torso_dormant torso_wake_1 torso_wake_1 torso_wake_2 torso_wake_2 torso_active torso_active
  cycle roll = torso_active torso_roll_l torso_active torso_roll_r
  pose wake frames 42..49
  pose roll frames 50..240
  heading tangent frames 205..240
}
cast orange_head = robot_head {
  at (-1.5, 0.9, 6)
  heading 180deg
  scheme red_metal = orange_metal
  height 1.5 faired frames 42..50
  color cornea (0, 0, 0) frame 1
  color cornea (1, 1, 1) faired frames 44..56
  heading tangent frames 205..240
}

cast purple = torso_dormant {
  at (1.5, 0, 6)
  heading 180deg
  scheme red_metal = purple_metal
  cycle rest = torso_dormant
  cycle wake = torso_dormant torso_dormant torso_wake_1 torso_wake_1 torso_wake_2 torso_wake_2 torso_active torso_active
  cycle roll = torso_active torso_roll_l torso_active torso_roll_r
  pose wake frames 44..51
  pose roll frames 52..240
  heading tangent frames 205..240
}
cast purple_head = robot_head {
  at (1.5, 0.9, 6)
  heading 180deg
  scheme red_metal = purple_metal
  height 1.5 faired frames 44..52
  color cornea (0, 0, 0) frame 1
  color cornea (1, 1, 1) faired frames 46..58
  heading tangent frames 205..240
}

cast white = torso_dormant {
  at (4.5, 0, 6)
  heading 180deg
  scheme red_metal = white_metal
  cycle rest = torso_dormant
  cycle wake = torso_dormant torso_dormant torso_wake_1 torso_wake_1 torso_wake_2 torso_wake_2 torso_active torso_active
  cycle roll = torso_active torso_roll_l torso_active torso_roll_r
  pose wake frames 46..53
  pose roll frames 54..240
  heading tangent frames 205..240
}
cast white_head = robot_head {
  at (4.5, 0.9, 6)
  heading 180deg
  scheme red_metal = white_metal
  height 1.5 faired frames 46..54
  color cornea (0, 0, 0) frame 1
  color cornea (1, 1, 1) faired frames 48..60
  heading tangent frames 205..240
}

cast blue = torso_dormant {
  at (7.5, 0, 6)
  heading 180deg
  scheme red_metal = blue_metal
  cycle rest = torso_dormant
  cycle wake = torso_dormant torso_dormant torso_wake_1 torso_wake_1 torso_wake_2 torso_wake_2 torso_active torso_active
  cycle roll = torso_active torso_roll_l torso_active torso_roll_r
  pose wake frames 48..55
  pose roll frames 56..240
  // Under the chief's gaze he topples over backwards, about the back of his base,
  // faster and faster (the acceleration curve), and crashes at frame 156. While
  // the monitor holds everyone's attention he gets up again.
  pivot (0, 0, -0.72)
  tilt 85deg accelerate frames 148..156
  tilt 0deg faired frames 186..198
  heading tangent frames 226..240
  // His coordination is gone: he wobbles as he rolls.
  stagger 3 swings 12deg frames 226..240
}
cast blue_head = robot_head {
  at (7.5, 0.9, 6)
  heading 180deg
  scheme red_metal = blue_metal
  height 1.5 faired frames 48..56
  color cornea (0, 0, 0) frame 1
  color cornea (1, 1, 1) faired frames 50..62
  // Knocked off by the fall: flung back, it drops to the floor under gravity.
  height 0 gravity frames 149..170
  cut 198
}
cast blue_head_askew = robot_head {
  scheme red_metal = blue_metal
  height 1.5
  heading 180deg
  tilt 18deg
  cue 199
  heading tangent offset 25deg frames 226..240
}

// The chief's inspection: he rolls along the row, easing from one robot to the next
// and pausing at each, until he reaches the blue robot; later he leads the way out,
// round past the monitor and across the front of the room.
track inspection = bspline (-3, 1) (-7.5, 3) (-4.5, 3) (-1.5, 3) (1.5, 3) (4.5, 3) (7.5, 3) (9.5, 0.5) (6, -3.5) (-2, -5.5) (-10, -7) (-18, -8)
path chief on inspection from frame 76 {
  double_framing
  ease 10 frames to (-7.5, 3)
  hold 4 frames
  ease 8 frames to (-4.5, 3)
  hold 3 frames
  ease 8 frames to (-1.5, 3)
  hold 3 frames
  ease 8 frames to (1.5, 3)
  hold 3 frames
  ease 8 frames to (4.5, 3)
  hold 3 frames
  ease 8 frames to (7.5, 3)
  hold 60 frames
  accelerate 10 frames for 1.5
  constant to end nowarn path_cut_by_scene_end
}
path blue_head on fling from frame 148 { ease 10 frames for 3.5 }
track fling = polyline (7.5, 6) (7.5, 11)

// The robots walk out of the room past the scene's end: the cuts are meant.
track green_exit = bspline (-7.5, 6) (-8.5, 1.5) (-8.25, -3.5) (-10, -6.5) (-18, -7.5)
path green on green_exit from frame 207 { double_framing; accelerate 10 frames for 1.2; constant to end nowarn path_cut_by_scene_end }
path green_head follows green
track yellow_exit = bspline (-4.5, 6) (-5.5, 1.5) (-6.75, -3.5) (-10, -6.5) (-18, -7.5)
path yellow on yellow_exit from frame 210 { double_framing; accelerate 10 frames for 1.2; constant to end nowarn path_cut_by_scene_end }
path yellow_head follows yellow
track orange_exit = bspline (-1.5, 6) (-2.5, 1.5) (-5.25, -3.5) (-10, -6.5) (-18, -7.5)
path orange on orange_exit from frame 213 { double_framing; accelerate 10 frames for 1.2; constant to end nowarn path_cut_by_scene_end }
path orange_head follows orange
track purple_exit = bspline (1.5, 6) (0.5, 1.5) (-3.75, -3.5) (-10, -6.5) (-18, -7.5)
path purple on purple_exit from frame 216 { double_framing; accelerate 10 frames for 1.2; constant to end nowarn path_cut_by_scene_end }
path purple_head follows purple
track white_exit = bspline (4.5, 6) (3.5, 1.5) (-2.25, -3.5) (-10, -6.5) (-18, -7.5)
path white on white_exit from frame 219 { double_framing; accelerate 10 frames for 1.2; constant to end nowarn path_cut_by_scene_end }
path white_head follows white
track blue_exit = bspline (7.5, 6) (6.5, 1.5) (-0.75, -3.5) (-10, -6.5) (-18, -7.5)
path blue on blue_exit from frame 226 { double_framing; accelerate 8 frames for 0.6; constant to end nowarn path_cut_by_scene_end }
path blue_head_askew follows blue

// Cameras.
camera wide { at (0, 6, -15); tilt -12deg; lens 55deg }
camera close { at (-2, 2.4, -1.5); heading point (-4.5, 6) frames 41..75; tilt -4deg; lens 45deg }
camera follow {
  at (0, 5, -7)
  tilt -14deg
  lens 45deg
  heading track chief frames 76..146
  heading point (7.5, 6) faired frames 147..156
}
camera dismay {
  at (3.5, 3, -2)
  heading point (7.5, 5) frames 157..180
  tilt -10deg
  lens 50deg
  // The ground shakes as the blue robot lands (single framed: staggers must be quick).
  stagger view 4 swings 2.5deg frames 157..165
}
camera monitor_cam {
  at (3, 4, 1.5)
  heading 82deg
  tilt 0deg
  zoom 45deg -> 30deg faired frames 181..195
}

shots {
  wide 1..40
  close 41..75
  follow 76..156
  dismay 157..180
  monitor_cam 181..205
  wide 206..240
}
