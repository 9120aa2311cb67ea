// Fig 5.10, the procession (§5.4.3 iv): three robots ride one B-spline path,
// each ten frames behind the one in front; the chief accelerates, rolls at
// constant speed and slows to a halt at the dome.
// Run: ctl compile examples/procession.ctl -o procession.table
// Render: ctl render examples/procession.ctl --frames 1-90x10 -o out/procession.####.png
scene "procession" { number 2; start 1; end 90; fps 25; width 320; set avenue_set }

material red_metal { color (0.8, 0.1, 0.1); surface 0.9; reflection 0.3 }
material blue_metal { color (0.1, 0.2, 0.8); surface 0.9; reflection 0.3 }
material stone { color (0.6, 0.6, 0.55); surface 0.8 }
material gold { color (0.9, 0.7, 0.2); surface 0.7; reflection 0.5; mirror 0.3 }

model paving {
  primitive floor = plane
  display floor made_of stone
}

// A half sphere: the lower half cut away by a cube.
model dome {
  primitive shell = sphere { scale 2.5 }
  primitive below = cube { center (0, -2.5, 0); scale 5 }
  display shell - below made_of gold
}

set avenue_set {
  model paving
  model dome at (13, 0, 13)
  light sun = infinite { direction (1, -2, 2); intensity 0.9 }
  background (0.45, 0.6, 0.85)
}

model robot {
  primitive body = cylinder { center (0, 0.6, 0); scale (0.4, 0.6, 0.4) }
  primitive head = sphere { center (0, 1.5, 0); scale 0.35 }
  display body + head made_of red_metal
}

cast chief = robot { mass 40 }
cast blue = robot { mass 25; scheme red_metal = blue_metal }
cast third = robot { mass 25 }

track avenue = bspline (-10, -6) (-4, -2) (0, 3) (6, 5) (10, 10) { resolution 12 }
path chief on avenue {
  accelerate 15 frames for 3
  constant to 25
  decelerate 12 frames to end
}
path blue follows chief lag 10 frames
path third follows blue lag 10 frames

camera main { at (0, 4, -16); lens 40deg; heading 10deg; tilt -8deg }
shots { main 1..90 }
