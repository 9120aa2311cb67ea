// A green cylinder, radius 0.5 and 1.4 high, tipped 25deg toward the camera: its top cap shows as an ellipse.
import "lib/stage.ctl"

scene "cylinder" { end 1; width 64; field 3:4; set stage }

model subject {
  primitive c = cylinder { center (0, 0.8, 0); rotation (-25, 0, 0) deg; scale (0.5, 1.4, 0.5) }
  display c made_of green
}

set stage {
  model floor
  model subject
  background (0.2, 0.25, 0.35)
}
