// A mirror: a thin slab standing on the right, turned to face the camera and the left,
// reflects the red sphere on the left (and the floor); the sphere is seen twice.
import "lib/stage.ctl"

scene "mirror" { end 1; width 64; field 3:4; set stage }

material looking_glass { color (0.85, 0.9, 1); surface 0.1; mirror 0.85 }

model subject {
  primitive m = cube { center (0.8, 1, 0.8); rotation (0, 35, 0) deg; scale (2.4, 2, 0.05) }
  primitive s = sphere { center (-0.9, 0.5, -0.5); scale 0.5 }
  display m made_of looking_glass
  display s made_of red
}

set stage {
  model floor
  model subject
  background (0.2, 0.25, 0.35)
}
