// The stdlib's materials (thesis Appendix A: MATERIAL, COLOR, SURFACE, REFLECTION,
// MIRROR, TRANSLUCENCY, ATTEN_RATE, REFRACTION). Every set and cast file imports
// this one; a file imported twice is read once, so import freely.

// Appendix A, as printed: the robot head's three materials.
material red_metal { color (1, 0, 0); surface 1; reflection 0 }
material black_eyes { color (0, 0, 0); surface 1 }
material cornea { color (1, 1, 1); surface 1 }

// Metals and glass.
material silver { color (0.75, 0.75, 0.78); surface 0.6; reflection 0.7; mirror 0.4 }
material chrome { color (0.9, 0.9, 0.92); surface 0.3; reflection 1; mirror 0.8 }
material gold { color (0.85, 0.65, 0.2); surface 0.7; reflection 0.8; mirror 0.3 }
material glass {
  color (0.9, 0.95, 1)
  surface 0.1
  reflection 0.8
  translucency 0.9
  atten_rate 0.05
  refraction 1.5
}

// The seven robots' paints (§5.4.1: "each painted in a different colour"): use them
// with a colour scheme, e.g. `scheme red_metal = blue_metal`.
material blue_metal { color (0.1, 0.25, 0.9); surface 0.9; reflection 0.3 }
material green_metal { color (0.1, 0.7, 0.2); surface 0.9; reflection 0.3 }
material yellow_metal { color (0.95, 0.8, 0.1); surface 0.9; reflection 0.3 }
material orange_metal { color (1, 0.5, 0.05); surface 0.9; reflection 0.3 }
material purple_metal { color (0.55, 0.15, 0.75); surface 0.9; reflection 0.3 }
material white_metal { color (0.92, 0.92, 0.9); surface 0.9; reflection 0.3 }

// Plain surfaces.
material rubber { color (0.08, 0.08, 0.08); surface 0.8 }
material matt_white { color (0.95, 0.95, 0.95) }
material matt_black { color (0.05, 0.05, 0.05) }
material plaster { color (0.85, 0.8, 0.7) }
material floorboard { color (0.55, 0.4, 0.25); reflection 0.1 }
material wood { color (0.6, 0.4, 0.2) }
material plastic_red { color (0.9, 0.1, 0.1); reflection 0.5 }
material plastic_blue { color (0.1, 0.3, 0.9); reflection 0.5 }
material plastic_yellow { color (1, 0.85, 0.1); reflection 0.5 }
material ivory { color (0.97, 0.95, 0.88); reflection 0.4 }

// Lamps and screens: a colour key (`color lamp (1, 1, 0.6) frames …`) makes them glow.
material lamp { color (1, 1, 0.8) }
material screen_off { color (0.05, 0.08, 0.06); reflection 0.6 }
material screen_glow { color (0.6, 1, 0.8) }
