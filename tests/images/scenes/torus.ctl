// A yellow torus, ring radius 0.8, tube 0.3, tipped 60deg about x: a ring seen from the front and above with its hole showing the floor.
import "lib/stage.ctl"

scene "torus" { end 1; width 64; field 3:4; set stage }

model subject {
  primitive t = torus { center (0, 0.9, 0); rotation (-60, 0, 0) deg; scale 0.8; tube 0.3 }
  display t made_of yellow
}

set stage {
  model floor
  model subject
  background (0.2, 0.25, 0.35)
}
