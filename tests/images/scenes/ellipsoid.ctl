// A red ellipsoid, semi-axes 1 wide, 0.45 high, 0.6 deep, lying on the floor: a flattened egg.
import "lib/stage.ctl"

scene "ellipsoid" { end 1; width 64; field 3:4; set stage }

model subject {
  primitive e = ellipsoid { center (0, 0.45, 0); scale (1, 0.45, 0.6) }
  display e made_of red
}

set stage {
  model floor
  model subject
  background (0.2, 0.25, 0.35)
}
