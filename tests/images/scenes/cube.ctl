// A yellow cube of edge 1.1 turned 35deg about y and tipped 20deg about x: three faces, each shaded differently.
import "lib/stage.ctl"

scene "cube" { end 1; width 64; field 3:4; set stage }

model subject {
  primitive c = cube { center (0, 0.8, 0); rotation (20, 35, 0) deg; scale 1.1 }
  display c made_of yellow
}

set stage {
  model floor
  model subject
  background (0.2, 0.25, 0.35)
}
