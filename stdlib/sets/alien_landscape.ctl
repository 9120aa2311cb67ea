// The alien landscape of "Hit the Show, MAC!" (§5.4.1, Plate 6, Fig 5.10): a
// strange purple plain dominated by a huge dome, the home of the degree show, with
// satellite dishes, rocks and alien plants about it. Ground 160 × 160 units at
// y = 0, centred on the origin. The dome (radius 12) stands at (0, 30) with its
// doorway (5 wide, 5 high) facing -z: the way in is from (0, 18) toward +z.
//
// The satellite dishes turn, so they are cast, not set models: cast
// `satellite_dish` (5.2 high) on the plinths at (-22, 22), (20, 26) and (-30, 4),
// and revolve their headings.
import "stdlib/materials.ctl"

material alien_soil { color (0.45, 0.25, 0.45); surface 0.9 }
material alien_rock { color (0.35, 0.3, 0.4); reflection 0.1 }
material alien_plant { color (0.2, 0.8, 0.55); reflection 0.3 }
material alien_bloom { color (1, 0.3, 0.6); reflection 0.5 }
material dome_skin { color (0.9, 0.92, 0.95); surface 0.8; reflection 0.6; mirror 0.15 }
material dome_inside { color (0.1, 0.08, 0.15) }

model alien_ground {
  primitive soil = cube { center (0, -0.05, 0); scale (160, 0.1, 160) }
  primitive crater = torus { center (14, 0, -6); scale (3, 0.4, 3); tube 0.2 }
  primitive crater2 = torus { center (-12, 0, -18); scale (2, 0.3, 2); tube 0.2 }
  display soil + crater + crater2 made_of alien_soil
}

model alien_dome {
  primitive shell = sphere { center (0, 0, 30); scale 12 }
  primitive hollow = sphere { center (0, 0, 30); scale 11.7 }
  primitive below = cube { center (0, -10, 30); scale (30, 20, 30) }
  primitive door = cube { center (0, 2.5, 18.5); scale (5, 5, 4) }
  primitive arch = cylinder { center (0, 5, 18.5); rotation (90, 0, 0) deg; scale (2.5, 4, 2.5) }
  primitive porch = cube { center (0, 3, 17.7); scale (6.4, 6, 1) }
  primitive porch_hole = cube { center (0, 2.5, 17.7); scale (5, 5, 1.4) }
  primitive floor = cylinder { center (0, 0.01, 30); scale (11.7, 0.02, 11.7) }
  primitive spire = cone { center (0, 13.2, 30); scale (0.6, 3, 0.6) }
  primitive ring = torus { center (0, 4, 30); scale (12.05, 1, 12.05); tube 0.015 }
  display shell - hollow - below - (door + arch) made_of dome_skin
  display porch - porch_hole - arch made_of silver
  display floor made_of dome_inside
  display spire + ring made_of silver
}

// Plinths for the three satellite dishes.
model alien_plinths {
  primitive p1 = cylinder { center (-22, 0.2, 22); scale (1.2, 0.4, 1.2) }
  primitive p2 = cylinder { center (20, 0.2, 26); scale (1.2, 0.4, 1.2) }
  primitive p3 = cylinder { center (-30, 0.2, 4); scale (1.2, 0.4, 1.2) }
  display p1 + p2 + p3 made_of silver
}

model alien_rocks {
  primitive r1 = ellipsoid { center (-8, 0.4, 2); rotation (0, 30, 10) deg; scale (1.6, 0.9, 1.1) }
  primitive r2 = ellipsoid { center (10, 0.6, 6); rotation (0, -20, 0) deg; scale (2.2, 1.3, 1.5) }
  primitive r3 = ellipsoid { center (16, 0.3, 16); scale (1, 0.6, 0.8) }
  primitive r4 = ellipsoid { center (-18, 0.8, 12); rotation (0, 50, -8) deg; scale (2.6, 1.8, 2) }
  primitive r5 = ellipsoid { center (6, 0.25, -14); scale (0.8, 0.5, 0.7) }
  primitive r6 = ellipsoid { center (-4, 0.3, -10); scale (0.7, 0.45, 0.9) }
  display r1 + r2 + r3 + r4 + r5 + r6 made_of alien_rock
}

model alien_plants {
  primitive stalk1 = cone { center (-6, 1.5, 12); scale (0.3, 3, 0.3) }
  primitive bloom1 = sphere { center (-6, 3.1, 12); scale 0.45 }
  primitive stalk2 = cone { center (8, 2, 12); scale (0.35, 4, 0.35) }
  primitive bloom2 = sphere { center (8, 4.1, 12); scale 0.55 }
  primitive stalk3 = cone { center (-14, 1.2, -4); scale (0.25, 2.4, 0.25) }
  primitive bloom3 = sphere { center (-14, 2.5, -4); scale 0.35 }
  primitive stalk4 = cone { center (13, 1.4, -2); scale (0.3, 2.8, 0.3) }
  primitive bloom4 = sphere { center (13, 2.9, -2); scale 0.4 }
  display stalk1 + stalk2 + stalk3 + stalk4 made_of alien_plant
  display bloom1 + bloom2 + bloom3 + bloom4 made_of alien_bloom
}

set alien_landscape {
  model alien_ground
  model alien_dome
  model alien_plinths
  model alien_rocks
  model alien_plants
  ground 0
  plan perspective height 70
  light alien_sun = infinite { direction (-0.5, -0.8, 0.6); color (1, 0.9, 0.75); intensity 0.8 }
  light alien_glow = point { at (0, 20, -10); color (0.7, 0.6, 1); intensity 0.4 }
  background (0.12, 0.05, 0.22)
}

// A satellite dish on its mast, 5.2 high: the bowl faces +z and looks up 35deg.
// Its origin is the foot of the mast, so a revolving heading turns it on the spot.
model satellite_dish {
  primitive mast = cylinder { center (0, 2.2, 0); scale (0.15, 3.6, 0.15) }
  primitive yoke = cube { center (0, 4, 0); scale (0.5, 0.3, 0.5) }
  primitive bowl = sphere { center (0, 4.3, 0.6); rotation (-35, 0, 0) deg; scale (1.6, 1.6, 0.5) }
  primitive scoop = sphere { center (0, 4.52, 0.92); rotation (-35, 0, 0) deg; scale (1.5, 1.5, 0.45) }
  primitive back = cube { center (0, 3.9, 0.05); rotation (-35, 0, 0) deg; scale (4, 4, 1.2) }
  primitive feed = cylinder { center (0, 4.8, 1.3); rotation (55, 0, 0) deg; scale (0.04, 1.4, 0.04) }
  primitive horn = sphere { center (0, 5.2, 1.9); scale 0.12 }
  display mast + yoke + feed made_of silver
  display bowl - scoop - back made_of white_metal
  display horn made_of gold
}
