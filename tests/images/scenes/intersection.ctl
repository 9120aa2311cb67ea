// Intersection: a cube of edge 1.2 and a sphere of radius 0.8, both centred 0.8 up: a cube with its corners rounded off.
import "lib/stage.ctl"

scene "intersection" { end 1; width 64; field 3:4; set stage }

model subject {
  primitive c = cube { center (0, 0.8, 0); rotation (0, 30, 0) deg; scale 1.2 }
  primitive s = sphere { center (0, 0.8, 0); scale 0.8 }
  display c * s made_of blue
}

set stage {
  model floor
  model subject
  background (0.2, 0.25, 0.35)
}
