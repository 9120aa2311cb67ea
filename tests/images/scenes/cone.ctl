// A blue cone, base radius 0.7 on the floor, apex 1.6 up: a lit triangle with a round base.
import "lib/stage.ctl"

scene "cone" { end 1; width 64; field 3:4; set stage }

model subject {
  primitive c = cone { center (0, 0.8, 0); scale (0.7, 1.6, 0.7) }
  display c made_of blue
}

set stage {
  model floor
  model subject
  background (0.2, 0.25, 0.35)
}
