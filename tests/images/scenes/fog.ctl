// Fog: five red spheres in a row going away from the camera, 2.5 apart. With fog 0.15
// each farther sphere is fainter, fading into the background colour; so does the floor.
import "lib/stage.ctl"

scene "fog" { end 1; width 64; field 3:4; set stage }

model subject {
  primitive a = sphere { center (-1.2, 0.5, -1); scale 0.5 }
  primitive b = sphere { center (-0.4, 0.5, 1.5); scale 0.5 }
  primitive c = sphere { center (0.4, 0.5, 4); scale 0.5 }
  primitive d = sphere { center (1.2, 0.5, 6.5); scale 0.5 }
  primitive e = sphere { center (2, 0.5, 9); scale 0.5 }
  display a + b + c + d + e made_of red
}

set stage {
  model floor
  model subject
  background (0.7, 0.7, 0.75)
  fog 0.15
}
