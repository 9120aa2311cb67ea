// A texture map: a sphere wearing tests/images/texture_red_blue.png (left half red, right
// half blue) wrapped about it, so its front is split down the middle into red and blue.
import "lib/stage.ctl"

scene "texture" { end 1; width 64; field 3:4; set stage }

material red_blue { texture "../texture_red_blue.png" }

model subject {
  primitive s = sphere { center (0, 0.8, 0); scale 0.8 }
  display s made_of red_blue
}

set stage {
  model floor
  model subject
  background (0.2, 0.25, 0.35)
}
