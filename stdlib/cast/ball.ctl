// Balls: the spheres of Figs 5.5 and 5.6. Radius 0.5, standing on y = 0 at the
// origin (so a fall under gravity that stops at the ground leaves it resting on it).
import "stdlib/materials.ctl"

model ball {
  primitive ball = sphere { center (0, 0.5, 0); scale 0.5 }
  display ball made_of plastic_red
}

// A beach ball: six coloured segments.
model beach_ball {
  primitive ball = sphere { center (0, 0.5, 0); scale 0.5 }
  primitive slice = cube { center (0, 0.5, 0.5); scale (0.3, 1.2, 1) }
  primitive slice2 = cube { center (0, 0.5, -0.5); scale (0.3, 1.2, 1) }
  primitive cap = sphere { center (0, 1, 0); scale (0.12, 0.02, 0.12) }
  display ball - slice - slice2 made_of plastic_blue
  display ball * (slice + slice2) made_of plastic_yellow
  display cap made_of matt_white
}
