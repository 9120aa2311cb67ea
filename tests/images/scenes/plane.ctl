// A plane on its own, turned 15deg about z: a red ground shaded from near to far, its
// horizon slanting against the background (no floor in this set).
import "lib/stage.ctl"

scene "plane" { end 1; width 64; field 3:4; set stage }

model subject {
  primitive p = plane { rotation (0, 0, 15) deg }
  display p made_of red
}

set stage {
  model subject
  background (0.2, 0.25, 0.35)
}
