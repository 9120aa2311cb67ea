// A child's toy that staggers (§5.3.3, Fig 5.4): a little wooden soldier on a round
// rocking base. Pushed from its equilibrium position it rocks to and fro, each swing
// smaller than the last. It stands on y = 0 and faces +z; it rocks about the centre
// of its base, so cast it with that pivot:
//   cast toy = rocking_toy { pivot (0, 0.5, 0); stagger 4 swings 25deg frames 10..50 }
// A stagger swings about the model's z axis by default (side to side as seen from
// a camera looking along +z); `about x` rocks it to and fro.
import "stdlib/materials.ctl"

model rocking_toy {
  primitive base = sphere { center (0, 0.5, 0); scale 0.5 }
  primitive base_top = cube { center (0, 0.75, 0); scale (1.2, 0.5, 1.2) }
  primitive body = cone { center (0, 1.2, 0); scale (0.42, 0.9, 0.42) }
  primitive belt = torus { center (0, 0.95, 0); scale 0.32; tube 0.12 }
  primitive head = sphere { center (0, 1.75, 0); scale 0.28 }
  primitive l_eye = sphere { center (-0.09, 1.8, 0.24); scale 0.04 }
  primitive r_eye = sphere { center (0.09, 1.8, 0.24); scale 0.04 }
  primitive cheeks = sphere { center (0, 1.68, 0.26); scale (0.05, 0.03, 0.03) }
  primitive hat = cylinder { center (0, 2.15, 0); scale (0.22, 0.45, 0.22) }
  primitive brim = cylinder { center (0, 1.96, 0); scale (0.3, 0.04, 0.3) }
  primitive plume = sphere { center (0, 2.45, 0); scale (0.06, 0.14, 0.06) }
  display base - base_top made_of plastic_red
  display body made_of plastic_blue
  display belt + plume made_of gold
  display head made_of ivory
  display l_eye + r_eye made_of black_eyes
  display cheeks made_of plastic_red
  display hat + brim made_of matt_black
}
