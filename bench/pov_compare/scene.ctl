// bench/pov_compare: the scene rendered by both ctl and POV-Ray 3.7 (bench/pov_compare/run).
// A room corner with a grey floor, two walls, a robot head of Appendix A
// (CSG: a hollow sphere trimmed by a cube, two eye holes), a glass sphere, a mirror
// sphere, a torus and a cone, under two point lights; a red ball rolls across the floor
// over the 100 frames, so the animation changes every frame.
scene "pov compare" { start 1; end 100; fps 25; width 768; set corner }

material floor_grey { color (0.6, 0.6, 0.55); reflection 0.2 }
material wall_cream { color (0.85, 0.8, 0.7) }
material red_metal { color (0.8, 0.15, 0.1); reflection 0.6 }
material black { color (0.05, 0.05, 0.05); reflection 0.3 }
material gold { color (0.9, 0.7, 0.2); reflection 0.8 }
material chrome { color (0.9, 0.9, 0.9); mirror 0.8; reflection 1 }
material glass {
  color (0.95, 0.95, 1)
  surface 0.1
  reflection 0.6
  translucency 0.9
  refraction 1.5
}
material teal { color (0.1, 0.6, 0.6); reflection 0.4 }

model room {
  primitive floor = plane
  primitive back = cube { center (0, 2.5, 4.1); scale (12, 5, 0.2) }
  primitive side = cube { center (-4.1, 2.5, 0); scale (0.2, 5, 12) }
  display floor made_of floor_grey
  display back + side made_of wall_cream
}

model furniture {
  primitive head = sphere { center (0, 1, 1); scale 0.7 }
  primitive head5 = sphere { center (0, 1, 1); scale 0.675 }
  primitive head2 = cube { center (0, 1.8, 1); scale 1.6 }
  primitive head3 = cylinder { center (0.25, 1.25, 0.4); scale (0.1, 0.2, 0.1) }
  primitive head4 = cylinder { center (-0.25, 1.25, 0.4); scale (0.1, 0.2, 0.1) }
  primitive eye = sphere { center (0.25, 1.25, 0.5); scale 0.075 }
  primitive lens = sphere { center (-1.6, 0.6, 0); scale 0.6 }
  primitive ball = sphere { center (1.8, 0.5, 1.5); scale 0.5 }
  primitive ring = torus { center (1.6, 0.2, -0.6); scale 0.6; tube 0.3 }
  primitive hat = cone { center (-2.5, 0.75, 2); scale (0.6, 1.5, 0.6) }
  display head2 * (head - head5) - head3 - head4 made_of red_metal
  display eye made_of black
  display lens made_of glass
  display ball made_of chrome
  display ring made_of gold
  display hat made_of teal
}

model red_ball {
  primitive b = sphere { center (0, 0.35, 0); scale 0.35 }
  display b made_of red_metal
}

set corner {
  model room
  model furniture
  light key = point { at (-3, 6, -5) }
  light fill = point { at (4, 4, -3); intensity 0.5 }
  background (0.2, 0.25, 0.35)
}

track across = bspline (-3, -1.5) (-1, -2) (1, -1.8) (3, -1.2)

cast roller = red_ball { heading tangent frames 1..100 }
path roller on across { ease 99 frames to end }

camera front { at (0.5, 2.2, -6); heading point (0, 1) frames 1..100; tilt -12deg; lens 45deg }
shots { front 1..100 }
render { samples 4 }
