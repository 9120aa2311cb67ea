// Three ducks of different size (§5.3.1, Fig 5.1): the largest is meant to be the
// heaviest and the smallest the lightest; give them masses in the script, e.g.
//   cast big = duck_large { mass 40 }
//   cast mid = duck_medium { mass 20 }
//   cast little = duck_small { mass 10 }
// and let the mass facility (`mass` in their paths) time their walk.
// duck_large is 1.3 high and 1.3 long; duck_medium is 0.8 of it, duck_small 0.6.
// Each stands on y = 0 and faces +z (heading 0).
import "stdlib/materials.ctl"

material duck_white { color (0.95, 0.95, 0.9) }
material beak_orange { color (1, 0.5, 0.05); reflection 0.3 }

// The largest.
model duck_large {
  primitive body = ellipsoid { center (0, 0.5, 0); scale (0.45, 0.35, 0.65) }
  primitive neck = ellipsoid { center (0, 0.8, 0.35); scale (0.15, 0.25, 0.15) }
  primitive head = sphere { center (0, 1.05, 0.45); scale 0.25 }
  primitive tail = cone { center (0, 0.7, -0.62); rotation (-60, 0, 0) deg; scale (0.15, 0.3, 0.08) }
  primitive l_wing = ellipsoid { center (-0.4, 0.6, -0.05); rotation (0, 0, -15) deg; scale (0.1, 0.2, 0.45) }
  primitive r_wing = ellipsoid { center (0.4, 0.6, -0.05); rotation (0, 0, 15) deg; scale (0.1, 0.2, 0.45) }
  primitive beak = cone { center (0, 1, 0.78); rotation (90, 0, 0) deg; scale (0.1, 0.25, 0.05) }
  primitive l_eye = sphere { center (-0.14, 1.13, 0.63); scale 0.04 }
  primitive r_eye = sphere { center (0.14, 1.13, 0.63); scale 0.04 }
  primitive l_leg = cylinder { center (-0.15, 0.12, 0.05); scale (0.04, 0.14, 0.04) }
  primitive r_leg = cylinder { center (0.15, 0.12, 0.05); scale (0.04, 0.14, 0.04) }
  primitive l_foot = ellipsoid { center (-0.15, 0.04, 0.15); scale (0.1, 0.04, 0.18) }
  primitive r_foot = ellipsoid { center (0.15, 0.04, 0.15); scale (0.1, 0.04, 0.18) }
  display body + neck + head + tail + l_wing + r_wing made_of duck_white
  display beak + l_leg + r_leg + l_foot + r_foot made_of beak_orange
  display l_eye + r_eye made_of black_eyes
}

// The middle one.
model duck_medium {
  primitive body = ellipsoid { center (0, 0.4, 0); scale (0.36, 0.28, 0.52) }
  primitive neck = ellipsoid { center (0, 0.64, 0.28); scale (0.12, 0.2, 0.12) }
  primitive head = sphere { center (0, 0.84, 0.36); scale 0.2 }
  primitive tail = cone { center (0, 0.56, -0.496); rotation (-60, 0, 0) deg; scale (0.12, 0.24, 0.064) }
  primitive l_wing = ellipsoid { center (-0.32, 0.48, -0.04); rotation (0, 0, -15) deg; scale (0.08, 0.16, 0.36) }
  primitive r_wing = ellipsoid { center (0.32, 0.48, -0.04); rotation (0, 0, 15) deg; scale (0.08, 0.16, 0.36) }
  primitive beak = cone { center (0, 0.8, 0.624); rotation (90, 0, 0) deg; scale (0.08, 0.2, 0.04) }
  primitive l_eye = sphere { center (-0.112, 0.904, 0.504); scale 0.032 }
  primitive r_eye = sphere { center (0.112, 0.904, 0.504); scale 0.032 }
  primitive l_leg = cylinder { center (-0.12, 0.096, 0.04); scale (0.032, 0.112, 0.032) }
  primitive r_leg = cylinder { center (0.12, 0.096, 0.04); scale (0.032, 0.112, 0.032) }
  primitive l_foot = ellipsoid { center (-0.12, 0.032, 0.12); scale (0.08, 0.032, 0.144) }
  primitive r_foot = ellipsoid { center (0.12, 0.032, 0.12); scale (0.08, 0.032, 0.144) }
  display body + neck + head + tail + l_wing + r_wing made_of duck_white
  display beak + l_leg + r_leg + l_foot + r_foot made_of beak_orange
  display l_eye + r_eye made_of black_eyes
}

// The smallest.
model duck_small {
  primitive body = ellipsoid { center (0, 0.3, 0); scale (0.27, 0.21, 0.39) }
  primitive neck = ellipsoid { center (0, 0.48, 0.21); scale (0.09, 0.15, 0.09) }
  primitive head = sphere { center (0, 0.63, 0.27); scale 0.15 }
  primitive tail = cone { center (0, 0.42, -0.372); rotation (-60, 0, 0) deg; scale (0.09, 0.18, 0.048) }
  primitive l_wing = ellipsoid { center (-0.24, 0.36, -0.03); rotation (0, 0, -15) deg; scale (0.06, 0.12, 0.27) }
  primitive r_wing = ellipsoid { center (0.24, 0.36, -0.03); rotation (0, 0, 15) deg; scale (0.06, 0.12, 0.27) }
  primitive beak = cone { center (0, 0.6, 0.468); rotation (90, 0, 0) deg; scale (0.06, 0.15, 0.03) }
  primitive l_eye = sphere { center (-0.084, 0.678, 0.378); scale 0.024 }
  primitive r_eye = sphere { center (0.084, 0.678, 0.378); scale 0.024 }
  primitive l_leg = cylinder { center (-0.09, 0.072, 0.03); scale (0.024, 0.084, 0.024) }
  primitive r_leg = cylinder { center (0.09, 0.072, 0.03); scale (0.024, 0.084, 0.024) }
  primitive l_foot = ellipsoid { center (-0.09, 0.024, 0.09); scale (0.06, 0.024, 0.108) }
  primitive r_foot = ellipsoid { center (0.09, 0.024, 0.09); scale (0.06, 0.024, 0.108) }
  display body + neck + head + tail + l_wing + r_wing made_of duck_white
  display beak + l_leg + r_leg + l_foot + r_foot made_of beak_orange
  display l_eye + r_eye made_of black_eyes
}
