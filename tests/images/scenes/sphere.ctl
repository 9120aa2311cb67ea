// A red sphere of radius 0.7 standing on the floor: a round, shaded disc with a highlight.
import "lib/stage.ctl"

scene "sphere" { end 1; width 64; field 3:4; set stage }

model subject {
  primitive s = sphere { center (0, 0.7, 0); scale 0.7 }
  display s made_of red
}

set stage {
  model floor
  model subject
  background (0.2, 0.25, 0.35)
}
