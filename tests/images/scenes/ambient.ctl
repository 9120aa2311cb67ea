// Ambient light: the shadow scene under a strong bluish ambient light, ambient
// (0.3, 0.3, 0.5) instead of the default 0.1: the shadows are lifted and tinted blue and
// the unlit sides of the sphere and the cube are no longer dark.
import "lib/stage.ctl"

scene "ambient" { end 1; width 64; field 3:4; set stage }

model subject {
  primitive s = sphere { center (-0.9, 1.3, 0.5); scale 0.4 }
  primitive c = cube { center (0.8, 0.3, -0.8); scale 0.6 }
  display s made_of red
  display c made_of blue
}

set stage {
  model floor
  model subject
  background (0.2, 0.25, 0.35)
  ambient (0.3, 0.3, 0.5)
}
