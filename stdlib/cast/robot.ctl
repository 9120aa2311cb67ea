// The robots of "Hit the Show, MAC!" (§5.4, Figs 5.7, 5.8, 5.11, Appendix A).
// A dustbin-like body on wheels with the Appendix A head on top, in red_metal: give
// each robot its own paint with a colour scheme (`scheme red_metal = blue_metal`).
//
// Conventions of every stdlib cast model: the model stands on y = 0 at its origin
// and faces +z, the direction of heading 0, so `heading tangent` makes it face where
// it goes. Sizes: the body is 0.72 in radius; an active robot is 2.2 high.
//
// Models
//   appendix_a_head        the head of Appendix A exactly as printed (faces -z, its
//                          centre 1 unit up: the thesis' own coordinates)
//   robot_head             the same head facing +z with its rim at y = 0, for a head
//                          cast on its own (Fig 5.11): at height 1.5 it sits on an
//                          active torso, at 0.9 it is sunk into a dormant one; a fall
//                          under gravity lands it on the floor
//   torso_dormant          the body resting on the floor, wheels in (Fig 5.8, left)
//   torso_wake_1, _2       the body rising and the wheels coming out
//   torso_active           the body up on its wheels (Fig 5.8, right)
//   torso_roll_l, _r       the body swung a little to the left and right: the
//                          rolling poses of Fig 5.7, e.g.
//                          `cycle roll = torso_active torso_roll_l torso_active torso_roll_r`
//   robot, robot_roll_l, robot_roll_r, robot_dormant
//                          head and body in one model, for robots whose head does not
//                          move on its own (the procession)
//
// A robot with a head of its own is two cast members: the torso with a path, the
// head on the torso's path with no lag (§5.4.3 vi):
//   cast chief = torso_dormant { cycle rest = torso_dormant; cycle wake = … }
//   cast chief_head = robot_head { height 0.9 }
//   path chief_head follows chief
// The eyes (the Appendix A cornea) turn from black to white with a colour key:
//   color cornea (0, 0, 0) -> (1, 1, 1) faired frames 20..40
import "stdlib/materials.ctl"

// Appendix A, "The Object Model used for the 'Robot' Character's Head", as printed.
model appendix_a_head {
  primitive head = sphere { center (0, 1, 0); scale 0.7 }
  primitive head5 = sphere { center (0, 1, 0); scale 0.675 }
  primitive head2 = cube { center (0, 1.8, 0); scale (1.6, 1.6, 1.6) }
  primitive head3 = cube { center (0.95, 1.95, -1.4); scale (1.8, 1.8, 2) }
  primitive head4 = cube { center (-0.95, 1.95, -1.4); scale (1.8, 1.8, 2) }
  primitive l_eye = sphere { center (0.25, 1.25, -0.5); scale 0.075 }
  primitive r_eye = sphere { center (-0.25, 1.25, -0.5); scale 0.075 }
  display head2 * (head - head5) - head3 - head4 made_of red_metal
  display head2 * head5 made_of cornea
  display l_eye made_of black_eyes
  display r_eye made_of black_eyes
}

// The head of Appendix A turned to face +z and moved down by 1 so that its rim is at
// y = 0: a red dome whose visor shows the white cornea and two black eyes.
model robot_head {
  primitive head = sphere { scale 0.7 }
  primitive head5 = sphere { scale 0.675 }
  primitive head2 = cube { center (0, 0.8, 0); scale (1.6, 1.6, 1.6) }
  primitive head3 = cube { center (-0.95, 0.95, 1.4); scale (1.8, 1.8, 2) }
  primitive head4 = cube { center (0.95, 0.95, 1.4); scale (1.8, 1.8, 2) }
  primitive l_eye = sphere { center (-0.25, 0.25, 0.5); scale 0.075 }
  primitive r_eye = sphere { center (0.25, 0.25, 0.5); scale 0.075 }
  display head2 * (head - head5) - head3 - head4 made_of red_metal
  display head2 * head5 made_of cornea
  display l_eye made_of black_eyes
  display r_eye made_of black_eyes
}

// The torso poses. The body is a drum 1.2 high with a lid ring and two bands; four
// wheels on struts. Dormant, the drum rests on the floor over its wheels; active,
// it stands 0.3 up on them.
model torso_dormant {
  primitive drum = cylinder { center (0, 0.6, 0); scale (0.72, 1.2, 0.72) }
  primitive lid = torus { center (0, 1.2, 0); scale 0.72; tube 0.06 }
  primitive band = torus { center (0, 0.35, 0); scale 0.73; tube 0.04 }
  primitive band2 = torus { center (0, 0.85, 0); scale 0.73; tube 0.04 }
  display drum made_of red_metal
  display lid + band + band2 made_of silver
}

model torso_wake_1 {
  primitive drum = cylinder { center (0, 0.7, 0); scale (0.72, 1.2, 0.72) }
  primitive lid = torus { center (0, 1.3, 0); scale 0.72; tube 0.06 }
  primitive band = torus { center (0, 0.45, 0); scale 0.73; tube 0.04 }
  primitive band2 = torus { center (0, 0.95, 0); scale 0.73; tube 0.04 }
  primitive w1 = cylinder { center (0.5, 0.15, 0.4); rotation (0, 0, 90) deg; scale (0.15, 0.1, 0.15) }
  primitive w2 = cylinder { center (-0.5, 0.15, 0.4); rotation (0, 0, 90) deg; scale (0.15, 0.1, 0.15) }
  primitive w3 = cylinder { center (0.5, 0.15, -0.4); rotation (0, 0, 90) deg; scale (0.15, 0.1, 0.15) }
  primitive w4 = cylinder { center (-0.5, 0.15, -0.4); rotation (0, 0, 90) deg; scale (0.15, 0.1, 0.15) }
  display drum made_of red_metal
  display lid + band + band2 made_of silver
  display w1 + w2 + w3 + w4 made_of rubber
}

model torso_wake_2 {
  primitive drum = cylinder { center (0, 0.8, 0); scale (0.72, 1.2, 0.72) }
  primitive lid = torus { center (0, 1.4, 0); scale 0.72; tube 0.06 }
  primitive band = torus { center (0, 0.55, 0); scale 0.73; tube 0.04 }
  primitive band2 = torus { center (0, 1.05, 0); scale 0.73; tube 0.04 }
  primitive w1 = cylinder { center (0.55, 0.17, 0.4); rotation (0, 0, 90) deg; scale (0.17, 0.1, 0.17) }
  primitive w2 = cylinder { center (-0.55, 0.17, 0.4); rotation (0, 0, 90) deg; scale (0.17, 0.1, 0.17) }
  primitive w3 = cylinder { center (0.55, 0.17, -0.4); rotation (0, 0, 90) deg; scale (0.17, 0.1, 0.17) }
  primitive w4 = cylinder { center (-0.55, 0.17, -0.4); rotation (0, 0, 90) deg; scale (0.17, 0.1, 0.17) }
  primitive axle = cube { center (0, 0.17, 0); scale (1.1, 0.08, 0.9) }
  display drum made_of red_metal
  display lid + band + band2 made_of silver
  display w1 + w2 + w3 + w4 made_of rubber
  display axle made_of silver
}

model torso_active {
  primitive drum = cylinder { center (0, 0.9, 0); scale (0.72, 1.2, 0.72) }
  primitive lid = torus { center (0, 1.5, 0); scale 0.72; tube 0.06 }
  primitive band = torus { center (0, 0.65, 0); scale 0.73; tube 0.04 }
  primitive band2 = torus { center (0, 1.15, 0); scale 0.73; tube 0.04 }
  primitive w1 = cylinder { center (0.6, 0.2, 0.4); rotation (0, 0, 90) deg; scale (0.2, 0.1, 0.2) }
  primitive w2 = cylinder { center (-0.6, 0.2, 0.4); rotation (0, 0, 90) deg; scale (0.2, 0.1, 0.2) }
  primitive w3 = cylinder { center (0.6, 0.2, -0.4); rotation (0, 0, 90) deg; scale (0.2, 0.1, 0.2) }
  primitive w4 = cylinder { center (-0.6, 0.2, -0.4); rotation (0, 0, 90) deg; scale (0.2, 0.1, 0.2) }
  primitive axle = cube { center (0, 0.25, 0); scale (1.2, 0.1, 0.9) }
  display drum made_of red_metal
  display lid + band + band2 made_of silver
  display w1 + w2 + w3 + w4 made_of rubber
  display axle made_of silver
}

// Fig 5.7: the body swings a little (2deg) over its wheels as the robot rolls.
model torso_roll_l {
  primitive drum = cylinder { center (-0.03, 0.9, 0); rotation (0, 0, 2) deg; scale (0.72, 1.2, 0.72) }
  primitive lid = torus { center (-0.05, 1.5, 0); rotation (0, 0, 2) deg; scale 0.72; tube 0.06 }
  primitive band = torus { center (-0.02, 0.65, 0); rotation (0, 0, 2) deg; scale 0.73; tube 0.04 }
  primitive band2 = torus { center (-0.04, 1.15, 0); rotation (0, 0, 2) deg; scale 0.73; tube 0.04 }
  primitive w1 = cylinder { center (0.6, 0.2, 0.4); rotation (0, 0, 90) deg; scale (0.2, 0.1, 0.2) }
  primitive w2 = cylinder { center (-0.6, 0.2, 0.4); rotation (0, 0, 90) deg; scale (0.2, 0.1, 0.2) }
  primitive w3 = cylinder { center (0.6, 0.2, -0.4); rotation (0, 0, 90) deg; scale (0.2, 0.1, 0.2) }
  primitive w4 = cylinder { center (-0.6, 0.2, -0.4); rotation (0, 0, 90) deg; scale (0.2, 0.1, 0.2) }
  primitive axle = cube { center (0, 0.25, 0); scale (1.2, 0.1, 0.9) }
  display drum made_of red_metal
  display lid + band + band2 made_of silver
  display w1 + w2 + w3 + w4 made_of rubber
  display axle made_of silver
}

model torso_roll_r {
  primitive drum = cylinder { center (0.03, 0.9, 0); rotation (0, 0, -2) deg; scale (0.72, 1.2, 0.72) }
  primitive lid = torus { center (0.05, 1.5, 0); rotation (0, 0, -2) deg; scale 0.72; tube 0.06 }
  primitive band = torus { center (0.02, 0.65, 0); rotation (0, 0, -2) deg; scale 0.73; tube 0.04 }
  primitive band2 = torus { center (0.04, 1.15, 0); rotation (0, 0, -2) deg; scale 0.73; tube 0.04 }
  primitive w1 = cylinder { center (0.6, 0.2, 0.4); rotation (0, 0, 90) deg; scale (0.2, 0.1, 0.2) }
  primitive w2 = cylinder { center (-0.6, 0.2, 0.4); rotation (0, 0, 90) deg; scale (0.2, 0.1, 0.2) }
  primitive w3 = cylinder { center (0.6, 0.2, -0.4); rotation (0, 0, 90) deg; scale (0.2, 0.1, 0.2) }
  primitive w4 = cylinder { center (-0.6, 0.2, -0.4); rotation (0, 0, 90) deg; scale (0.2, 0.1, 0.2) }
  primitive axle = cube { center (0, 0.25, 0); scale (1.2, 0.1, 0.9) }
  display drum made_of red_metal
  display lid + band + band2 made_of silver
  display w1 + w2 + w3 + w4 made_of rubber
  display axle made_of silver
}

// Head and body in one: the head of robot_head sitting on the torso (rim at 1.5).
model robot {
  primitive head = sphere { center (0, 1.5, 0); scale 0.7 }
  primitive head5 = sphere { center (0, 1.5, 0); scale 0.675 }
  primitive head2 = cube { center (0, 2.3, 0); scale (1.6, 1.6, 1.6) }
  primitive head3 = cube { center (-0.95, 2.45, 1.4); scale (1.8, 1.8, 2) }
  primitive head4 = cube { center (0.95, 2.45, 1.4); scale (1.8, 1.8, 2) }
  primitive l_eye = sphere { center (-0.25, 1.75, 0.5); scale 0.075 }
  primitive r_eye = sphere { center (0.25, 1.75, 0.5); scale 0.075 }
  primitive drum = cylinder { center (0, 0.9, 0); scale (0.72, 1.2, 0.72) }
  primitive lid = torus { center (0, 1.5, 0); scale 0.72; tube 0.06 }
  primitive band = torus { center (0, 0.65, 0); scale 0.73; tube 0.04 }
  primitive band2 = torus { center (0, 1.15, 0); scale 0.73; tube 0.04 }
  primitive w1 = cylinder { center (0.6, 0.2, 0.4); rotation (0, 0, 90) deg; scale (0.2, 0.1, 0.2) }
  primitive w2 = cylinder { center (-0.6, 0.2, 0.4); rotation (0, 0, 90) deg; scale (0.2, 0.1, 0.2) }
  primitive w3 = cylinder { center (0.6, 0.2, -0.4); rotation (0, 0, 90) deg; scale (0.2, 0.1, 0.2) }
  primitive w4 = cylinder { center (-0.6, 0.2, -0.4); rotation (0, 0, 90) deg; scale (0.2, 0.1, 0.2) }
  primitive axle = cube { center (0, 0.25, 0); scale (1.2, 0.1, 0.9) }
  display head2 * (head - head5) - head3 - head4 + drum made_of red_metal
  display head2 * head5 made_of cornea
  display l_eye + r_eye made_of black_eyes
  display lid + band + band2 + axle made_of silver
  display w1 + w2 + w3 + w4 made_of rubber
}

model robot_roll_l {
  primitive head = sphere { center (0, 1.5, 0); scale 0.7 }
  primitive head5 = sphere { center (0, 1.5, 0); scale 0.675 }
  primitive head2 = cube { center (0, 2.3, 0); scale (1.6, 1.6, 1.6) }
  primitive head3 = cube { center (-0.95, 2.45, 1.4); scale (1.8, 1.8, 2) }
  primitive head4 = cube { center (0.95, 2.45, 1.4); scale (1.8, 1.8, 2) }
  primitive l_eye = sphere { center (-0.25, 1.75, 0.5); scale 0.075 }
  primitive r_eye = sphere { center (0.25, 1.75, 0.5); scale 0.075 }
  primitive drum = cylinder { center (-0.03, 0.9, 0); rotation (0, 0, 2) deg; scale (0.72, 1.2, 0.72) }
  primitive lid = torus { center (-0.05, 1.5, 0); rotation (0, 0, 2) deg; scale 0.72; tube 0.06 }
  primitive band = torus { center (-0.02, 0.65, 0); rotation (0, 0, 2) deg; scale 0.73; tube 0.04 }
  primitive band2 = torus { center (-0.04, 1.15, 0); rotation (0, 0, 2) deg; scale 0.73; tube 0.04 }
  primitive w1 = cylinder { center (0.6, 0.2, 0.4); rotation (0, 0, 90) deg; scale (0.2, 0.1, 0.2) }
  primitive w2 = cylinder { center (-0.6, 0.2, 0.4); rotation (0, 0, 90) deg; scale (0.2, 0.1, 0.2) }
  primitive w3 = cylinder { center (0.6, 0.2, -0.4); rotation (0, 0, 90) deg; scale (0.2, 0.1, 0.2) }
  primitive w4 = cylinder { center (-0.6, 0.2, -0.4); rotation (0, 0, 90) deg; scale (0.2, 0.1, 0.2) }
  primitive axle = cube { center (0, 0.25, 0); scale (1.2, 0.1, 0.9) }
  display head2 * (head - head5) - head3 - head4 + drum made_of red_metal
  display head2 * head5 made_of cornea
  display l_eye + r_eye made_of black_eyes
  display lid + band + band2 + axle made_of silver
  display w1 + w2 + w3 + w4 made_of rubber
}

model robot_roll_r {
  primitive head = sphere { center (0, 1.5, 0); scale 0.7 }
  primitive head5 = sphere { center (0, 1.5, 0); scale 0.675 }
  primitive head2 = cube { center (0, 2.3, 0); scale (1.6, 1.6, 1.6) }
  primitive head3 = cube { center (-0.95, 2.45, 1.4); scale (1.8, 1.8, 2) }
  primitive head4 = cube { center (0.95, 2.45, 1.4); scale (1.8, 1.8, 2) }
  primitive l_eye = sphere { center (-0.25, 1.75, 0.5); scale 0.075 }
  primitive r_eye = sphere { center (0.25, 1.75, 0.5); scale 0.075 }
  primitive drum = cylinder { center (0.03, 0.9, 0); rotation (0, 0, -2) deg; scale (0.72, 1.2, 0.72) }
  primitive lid = torus { center (0.05, 1.5, 0); rotation (0, 0, -2) deg; scale 0.72; tube 0.06 }
  primitive band = torus { center (0.02, 0.65, 0); rotation (0, 0, -2) deg; scale 0.73; tube 0.04 }
  primitive band2 = torus { center (0.04, 1.15, 0); rotation (0, 0, -2) deg; scale 0.73; tube 0.04 }
  primitive w1 = cylinder { center (0.6, 0.2, 0.4); rotation (0, 0, 90) deg; scale (0.2, 0.1, 0.2) }
  primitive w2 = cylinder { center (-0.6, 0.2, 0.4); rotation (0, 0, 90) deg; scale (0.2, 0.1, 0.2) }
  primitive w3 = cylinder { center (0.6, 0.2, -0.4); rotation (0, 0, 90) deg; scale (0.2, 0.1, 0.2) }
  primitive w4 = cylinder { center (-0.6, 0.2, -0.4); rotation (0, 0, 90) deg; scale (0.2, 0.1, 0.2) }
  primitive axle = cube { center (0, 0.25, 0); scale (1.2, 0.1, 0.9) }
  display head2 * (head - head5) - head3 - head4 + drum made_of red_metal
  display head2 * head5 made_of cornea
  display l_eye + r_eye made_of black_eyes
  display lid + band + band2 + axle made_of silver
  display w1 + w2 + w3 + w4 made_of rubber
}

// A dormant robot in one model: the head sunk into the body, the wheels in.
model robot_dormant {
  primitive head = sphere { center (0, 0.9, 0); scale 0.7 }
  primitive head5 = sphere { center (0, 0.9, 0); scale 0.675 }
  primitive head2 = cube { center (0, 1.7, 0); scale (1.6, 1.6, 1.6) }
  primitive head3 = cube { center (-0.95, 1.85, 1.4); scale (1.8, 1.8, 2) }
  primitive head4 = cube { center (0.95, 1.85, 1.4); scale (1.8, 1.8, 2) }
  primitive drum = cylinder { center (0, 0.6, 0); scale (0.72, 1.2, 0.72) }
  primitive lid = torus { center (0, 1.2, 0); scale 0.72; tube 0.06 }
  primitive band = torus { center (0, 0.35, 0); scale 0.73; tube 0.04 }
  primitive band2 = torus { center (0, 0.85, 0); scale 0.73; tube 0.04 }
  display head2 * (head - head5) - head3 - head4 + drum made_of red_metal
  display head2 * head5 made_of matt_black
  display lid + band + band2 made_of silver
}
