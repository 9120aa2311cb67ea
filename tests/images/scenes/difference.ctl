// Difference: a cube of edge 1.2 minus a cylinder of radius 0.35 along z: a square block
// with a round hole through it, the floor behind seen through the hole.
import "lib/stage.ctl"

scene "difference" { end 1; width 64; field 3:4; set stage }

model subject {
  primitive c = cube { center (0, 0.9, 0); scale 1.2 }
  primitive h = cylinder { center (0, 0.9, 0); rotation (90, 0, 0) deg; scale (0.35, 2, 0.35) }
  display c - h made_of green
}

set stage {
  model floor
  model subject
  background (0.2, 0.25, 0.35)
}
