// Refraction: a glass sphere in front of a wall that is red on the left and blue on the
// right. The sphere acts as a lens and turns the wall over: blue on its left, red on its
// right.
import "lib/stage.ctl"

scene "refraction" { end 1; width 64; field 3:4; set stage }

material clear_glass {
  color (0.95, 0.95, 1)
  surface 0.05
  reflection 0.5
  translucency 0.9
  refraction 1.5
}

model subject {
  primitive g = sphere { center (0, 0.85, -1.5); scale 0.75 }
  primitive l = cube { center (-1.5, 1.5, 2); scale (3, 3, 0.2) }
  primitive r = cube { center (1.5, 1.5, 2); scale (3, 3, 0.2) }
  display g made_of clear_glass
  display l made_of red
  display r made_of blue
}

set stage {
  model floor
  model subject
  background (0.2, 0.25, 0.35)
}
