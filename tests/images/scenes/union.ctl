// Union: a red sphere and a cube, the sphere's right half bulging out of the cube's left face, all one colour.
import "lib/stage.ctl"

scene "union" { end 1; width 64; field 3:4; set stage }

model subject {
  primitive s = sphere { center (-0.4, 0.7, 0); scale 0.6 }
  primitive c = cube { center (0.4, 0.5, 0); rotation (0, 20, 0) deg; scale 1 }
  display s + c made_of red
}

set stage {
  model floor
  model subject
  background (0.2, 0.25, 0.35)
}
