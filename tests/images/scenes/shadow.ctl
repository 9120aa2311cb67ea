// Shadows: a sphere held 1.3 above the floor and a cube standing on it. The key light,
// up and to the left, throws the sphere's shadow on the floor behind it, in the middle, and
// the cube's shadow to the right of the cube.
import "lib/stage.ctl"

scene "shadow" { end 1; width 64; field 3:4; set stage }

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
}
