// Nested CSG: (cube * sphere) - (three cylinders): a cube with rounded corners, turned
// 30deg, with round holes bored through it along its three axes; the floor and the
// background show through the holes.
import "lib/stage.ctl"

scene "nested_csg" { end 1; width 64; field 3:4; set stage }

model subject {
  primitive c = cube { center (0, 0.9, 0); rotation (0, 30, 0) deg; scale 1.2 }
  primitive s = sphere { center (0, 0.9, 0); scale 0.8 }
  primitive x = cylinder { center (0, 0.9, 0); rotation (90, 120, 0) deg; scale (0.35, 2, 0.35) }
  primitive y = cylinder { center (0, 0.9, 0); scale (0.35, 2, 0.35) }
  primitive z = cylinder { center (0, 0.9, 0); rotation (90, 30, 0) deg; scale (0.35, 2, 0.35) }
  display (c * s) - (x + y + z) made_of yellow
}

set stage {
  model floor
  model subject
  background (0.2, 0.25, 0.35)
}
