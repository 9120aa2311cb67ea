// The robots' room of "Hit the Show, MAC!" (§5.4.1): a dimly lit room with a large
// window covered by a Venetian blind on the far wall, an alarm clock on the wall
// above the window and a large television monitor mounted on the right-hand wall.
// Floor 24 × 20 units: x from -12 to 12, z from -8 to 12; the far wall at z = 12,
// the monitor's wall at x = 12; walls 7.5 high; open toward -z for the cameras.
//
// The parts that act are models to cast in a script, not set models:
// room_monitor_off and room_advert_1..3 (the monitor's screen, in front of its
// housing: cast it `at (11.1, 0, 3)` with heading 90deg to face the room),
// room_alarm_bell (the clock's bell: cast it `at (0, 0, 11.7)`; key
// `color lamp …` to flash it).
import "stdlib/materials.ctl"

material room_wall { color (0.55, 0.55, 0.6) }
material room_floor { color (0.35, 0.3, 0.28); reflection 0.2 }
material blind_slat { color (0.9, 0.88, 0.8); reflection 0.2 }
material night_sky { color (0.1, 0.12, 0.3) }
material clock_face { color (0.95, 0.95, 0.85) }

model room_shell {
  primitive floor = cube { center (0, -0.05, 2); scale (24, 0.1, 20) }
  primitive back = cube { center (0, 3.75, 12.15); scale (24.6, 7.5, 0.3) }
  primitive window_hole = cube { center (0, 3.5, 12.15); scale (6, 3.5, 0.5) }
  primitive left = cube { center (-12.15, 3.75, 2); scale (0.3, 7.5, 20) }
  primitive right = cube { center (12.15, 3.75, 2); scale (0.3, 7.5, 20) }
  primitive outside = cube { center (0, 3.5, 13); scale (6.2, 3.7, 0.1) }
  display floor made_of room_floor
  display back - window_hole + left + right made_of room_wall
  display outside made_of night_sky
}

// The window's frame and its Venetian blind: nine slats, tilted 30deg.
model room_window {
  primitive frame = cube { center (0, 3.5, 12); scale (6.4, 3.9, 0.2) }
  primitive opening = cube { center (0, 3.5, 12); scale (6, 3.5, 0.4) }
  primitive s1 = cube { center (0, 5.05, 11.85); rotation (30, 0, 0) deg; scale (6, 0.05, 0.35) }
  primitive s2 = cube { center (0, 4.7, 11.85); rotation (30, 0, 0) deg; scale (6, 0.05, 0.35) }
  primitive s3 = cube { center (0, 4.35, 11.85); rotation (30, 0, 0) deg; scale (6, 0.05, 0.35) }
  primitive s4 = cube { center (0, 4, 11.85); rotation (30, 0, 0) deg; scale (6, 0.05, 0.35) }
  primitive s5 = cube { center (0, 3.65, 11.85); rotation (30, 0, 0) deg; scale (6, 0.05, 0.35) }
  primitive s6 = cube { center (0, 3.3, 11.85); rotation (30, 0, 0) deg; scale (6, 0.05, 0.35) }
  primitive s7 = cube { center (0, 2.95, 11.85); rotation (30, 0, 0) deg; scale (6, 0.05, 0.35) }
  primitive s8 = cube { center (0, 2.6, 11.85); rotation (30, 0, 0) deg; scale (6, 0.05, 0.35) }
  primitive s9 = cube { center (0, 2.25, 11.85); rotation (30, 0, 0) deg; scale (6, 0.05, 0.35) }
  primitive rail = cube { center (0, 5.3, 11.85); scale (6.2, 0.15, 0.3) }
  primitive cord = cylinder { center (2.7, 3.5, 11.7); scale (0.02, 3.6, 0.02) }
  display frame - opening made_of wood
  display s1 + s2 + s3 + s4 + s5 + s6 + s7 + s8 + s9 + rail made_of blind_slat
  display cord made_of matt_white
}

// The alarm clock above the window: a round face with two hands.
model room_clock {
  primitive case = cylinder { center (0, 6.3, 11.85); rotation (90, 0, 0) deg; scale (0.7, 0.3, 0.7) }
  primitive face = cylinder { center (0, 6.3, 11.69); rotation (90, 0, 0) deg; scale (0.6, 0.04, 0.6) }
  primitive hour = cube { center (0.15, 6.4, 11.65); rotation (0, 0, 30) deg; scale (0.08, 0.35, 0.02) }
  primitive minute = cube { center (-0.1, 6.5, 11.64); rotation (0, 0, -20) deg; scale (0.05, 0.5, 0.02) }
  primitive leg_l = cylinder { center (-0.45, 5.55, 11.8); rotation (0, 0, -30) deg; scale (0.05, 0.3, 0.05) }
  primitive leg_r = cylinder { center (0.45, 5.55, 11.8); rotation (0, 0, 30) deg; scale (0.05, 0.3, 0.05) }
  display case + leg_l + leg_r made_of silver
  display face made_of clock_face
  display hour + minute made_of matt_black
}

// The monitor's housing and bracket on the right-hand wall (its screen is a cast member).
model room_monitor {
  primitive box = cube { center (11.55, 4, 3); scale (0.8, 2.6, 3.6) }
  primitive bracket = cube { center (11.9, 2.5, 3); scale (0.2, 0.6, 0.6) }
  display box + bracket made_of matt_black
}

set robot_room {
  model room_shell
  model room_window
  model room_clock
  model room_monitor
  ground 0
  plan perspective height 24
  light ceiling = point { at (0, 7, 1); intensity 0.35 }
  light moonlight = infinite { direction (0.2, -0.6, -1); color (0.7, 0.75, 1); intensity 0.25 }
  background (0, 0, 0)
}

// The monitor's screen, facing -z in its own space (cast it with heading 90deg at
// (11.1, 0, 3) so that it faces the room): 3.2 wide, 2.2 high, centred 4 up.
model room_monitor_off {
  primitive glass = cube { center (0, 4, 0); scale (3.2, 2.2, 0.05) }
  display glass made_of screen_off
}

// The advert for the degree show, three poses: a dome on a hill, a robot rolls up.
model room_advert_1 {
  primitive glass = cube { center (0, 4, 0); scale (3.2, 2.2, 0.05) }
  primitive hill = cylinder { center (0, 3.2, -0.04); rotation (90, 0, 0) deg; scale (1.5, 0.02, 0.3) }
  primitive dome = sphere { center (0.6, 3.3, -0.04); scale (0.5, 0.5, 0.02) }
  primitive bot = cylinder { center (-1.2, 3.4, -0.05); rotation (90, 0, 0) deg; scale (0.12, 0.02, 0.2) }
  display glass made_of screen_glow
  display hill made_of green_metal
  display dome made_of white_metal
  display bot made_of red_metal
}
model room_advert_2 {
  primitive glass = cube { center (0, 4, 0); scale (3.2, 2.2, 0.05) }
  primitive hill = cylinder { center (0, 3.2, -0.04); rotation (90, 0, 0) deg; scale (1.5, 0.02, 0.3) }
  primitive dome = sphere { center (0.6, 3.3, -0.04); scale (0.5, 0.5, 0.02) }
  primitive bot = cylinder { center (-0.7, 3.4, -0.05); rotation (90, 0, 0) deg; scale (0.12, 0.02, 0.2) }
  primitive star = sphere { center (-0.9, 4.6, -0.04); scale (0.15, 0.15, 0.02) }
  display glass made_of screen_glow
  display hill made_of green_metal
  display dome made_of white_metal
  display bot made_of red_metal
  display star made_of yellow_metal
}
model room_advert_3 {
  primitive glass = cube { center (0, 4, 0); scale (3.2, 2.2, 0.05) }
  primitive hill = cylinder { center (0, 3.2, -0.04); rotation (90, 0, 0) deg; scale (1.5, 0.02, 0.3) }
  primitive dome = sphere { center (0.6, 3.3, -0.04); scale (0.5, 0.5, 0.02) }
  primitive bot = cylinder { center (-0.2, 3.4, -0.05); rotation (90, 0, 0) deg; scale (0.12, 0.02, 0.2) }
  primitive star = sphere { center (0.9, 4.6, -0.04); scale (0.2, 0.2, 0.02) }
  display glass made_of screen_glow
  display hill made_of green_metal
  display dome made_of white_metal
  display bot made_of red_metal
  display star made_of yellow_metal
}

// The alarm clock's bell on top of the clock (cast it at (0, 0, 11.7)): key its lamp
// colour to make it flash.
model room_alarm_bell {
  primitive bell = sphere { center (0, 7.05, 0); scale (0.3, 0.25, 0.3) }
  primitive cut = cube { center (0, 6.8, 0); scale (0.8, 0.5, 0.8) }
  primitive knob = sphere { center (0, 7.33, 0); scale 0.06 }
  display bell - cut made_of lamp
  display knob made_of silver
}
