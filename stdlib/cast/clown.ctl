// The clown (§5.3.2, Fig 5.3): a character to stand in the wind. 2.95 high, standing
// on y = 0 at its origin and facing +z. Its origin is between its feet, so the wind's
// tilt (about the cast member's pivot, (0, 0, 0) by default) leans it over from the
// ground: give it a mass below the wind's strength, e.g.
//   cast coco = clown { mass 20 }
//   wind force 5 from 90deg      // strength 31: it leans 31/20 = 1.55deg and drifts
import "stdlib/materials.ctl"

material clown_white { color (1, 0.95, 0.9) }
material clown_suit { color (0.95, 0.8, 0.1) }
material clown_blue { color (0.15, 0.3, 0.9) }
material clown_red { color (0.95, 0.05, 0.05); reflection 0.5 }
material clown_hair { color (1, 0.45, 0) }

model clown {
  primitive l_shoe = ellipsoid { center (-0.25, 0.1, 0.15); scale (0.18, 0.1, 0.35) }
  primitive r_shoe = ellipsoid { center (0.25, 0.1, 0.15); scale (0.18, 0.1, 0.35) }
  primitive l_leg = cylinder { center (-0.2, 0.55, 0); scale (0.14, 0.9, 0.14) }
  primitive r_leg = cylinder { center (0.2, 0.55, 0); scale (0.14, 0.9, 0.14) }
  primitive body = ellipsoid { center (0, 1.35, 0); scale (0.5, 0.55, 0.4) }
  primitive b1 = sphere { center (0, 1.55, 0.38); scale 0.06 }
  primitive b2 = sphere { center (0, 1.3, 0.41); scale 0.06 }
  primitive b3 = sphere { center (0, 1.05, 0.37); scale 0.06 }
  primitive l_arm = ellipsoid { center (-0.6, 1.4, 0); rotation (0, 0, -30) deg; scale (0.12, 0.45, 0.12) }
  primitive r_arm = ellipsoid { center (0.6, 1.4, 0); rotation (0, 0, 30) deg; scale (0.12, 0.45, 0.12) }
  primitive l_hand = sphere { center (-0.82, 1.02, 0); scale 0.11 }
  primitive r_hand = sphere { center (0.82, 1.02, 0); scale 0.11 }
  primitive ruff = torus { center (0, 1.85, 0); scale (0.35, 0.5, 0.35); tube 0.3 }
  primitive head = sphere { center (0, 2.2, 0); scale 0.3 }
  primitive nose = sphere { center (0, 2.17, 0.3); scale 0.08 }
  primitive l_eye = sphere { center (-0.1, 2.3, 0.26); scale 0.035 }
  primitive r_eye = sphere { center (0.1, 2.3, 0.26); scale 0.035 }
  primitive l_hair = sphere { center (-0.28, 2.25, -0.05); scale 0.14 }
  primitive r_hair = sphere { center (0.28, 2.25, -0.05); scale 0.14 }
  primitive hat = cone { center (0, 2.68, 0); scale (0.22, 0.5, 0.22) }
  primitive pompom = sphere { center (0, 2.93, 0); scale 0.07 }
  display l_shoe + r_shoe + nose + b1 + b2 + b3 made_of clown_red
  display l_leg + r_leg + hat made_of clown_blue
  display body + l_arm + r_arm made_of clown_suit
  display l_hand + r_hand + ruff + head + pompom made_of clown_white
  display l_eye + r_eye made_of black_eyes
  display l_hair + r_hair made_of clown_hair
}
