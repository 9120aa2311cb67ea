// Inspection (thesis §5.4.3 ii): the chief robot rolls along a B-spline track;
// the blue robot follows ten frames behind. Check it with: ctl check examples/inspection.ctl
scene "inspection" { number 1; start 1; end 120; fps 25; field 36:50; width 320; set studio }

material red_metal { color (1, 0, 0); surface 1 }
material black { color (0, 0, 0) }
material concrete { color (0.55, 0.55, 0.5) }

model robot {
  primitive head = sphere { center (0, 1, 0); scale 0.7 }
  primitive head5 = sphere { center (0, 1, 0); scale 0.675 }
  primitive head2 = cube { center (0, 1.8, 0); scale (1.6, 1.6, 1.6) }
  primitive eye = sphere { center (0.25, 1.25, -0.5); scale 0.075 }
  display head2 * (head - head5) made_of red_metal
  display eye made_of black
}

// The floor the robots roll on, lit by the set's sun from frame 1.
model ground_slab {
  primitive slab = cube { center (0, -0.05, 0); scale (40, 0.1, 40) }
  display slab made_of concrete
}

set studio {
  model ground_slab
  model robot at (5, 0, 5)
  ground 0
  plan perspective height 20
  light sun = infinite { direction (0, -1, 1); intensity 0.8 }
}

cast chief = robot { mass 40; air_resistance 0.1 }
cast blue = robot { mass 25 }

track floor = bspline (2, -4) (6, 0) (2, 6) (-4, 3) { resolution 12 }
path chief on floor {
  accelerate 12 frames for 4
  constant to 11
  decelerate 16 frames to end
}
path blue follows chief lag 10 frames

camera main {
  at (0, 3, -12)
  lens 45deg
  heading point (2, 1) frames 1..60
  heading track chief frames 60..120
  zoom 30deg -> 50deg faired frames 40..80
  stagger view 4 swings 3deg frames 96..110
}
light key = point { at (-8, 10, -21); intensity 0.3 -> 1 linear frames 1..25 }
wind force 5 from 90deg
gravity 10 per frame2
shots { main 1..120 }
