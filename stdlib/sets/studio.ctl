// The studio: the three-walled room of Figs 2.2 and 2.3, with its cone on the floor
// and the objects mounted on its walls. 20 × 20 units of floor, centred on the
// origin; walls 6 high on the left (x = -10), right (x = 10) and far (z = 10) sides,
// open toward -z, where a camera looking along +z (heading 0) stands.
// Use it with `scene { set studio }`.
import "stdlib/materials.ctl"

model studio_room {
  primitive floor = cube { center (0, -0.05, 0); scale (20, 0.1, 20) }
  primitive back = cube { center (0, 3, 10.1); scale (20.4, 6, 0.2) }
  primitive left = cube { center (-10.1, 3, 0); scale (0.2, 6, 20) }
  primitive right = cube { center (10.1, 3, 0); scale (0.2, 6, 20) }
  display floor made_of floorboard
  display back + left + right made_of plaster
}

// The cone standing on the floor (Fig 2.3: distorted in the perspective plan,
// clear in the parallel one).
model studio_cone {
  primitive cone = cone { center (0, 1.5, 0); scale (1.2, 3, 1.2) }
  display cone made_of plastic_blue
}

// Objects on the walls: a framed picture on the far wall, a shelf with a vase on
// the left wall, a round mirror on the right wall.
model studio_wall_objects {
  primitive frame = cube { center (0, 3.5, 9.95); scale (4, 2.5, 0.1) }
  primitive canvas = cube { center (0, 3.5, 9.88); scale (3.6, 2.1, 0.06) }
  primitive shelf = cube { center (-9.6, 2.5, 2); scale (0.8, 0.1, 3) }
  primitive vase = cylinder { center (-9.6, 3, 2.5); scale (0.25, 0.9, 0.25) }
  primitive ball = sphere { center (-9.6, 2.8, 1.2); scale 0.25 }
  primitive mirror = cylinder { center (9.97, 3.5, -1); rotation (0, 0, 90) deg; scale (1.2, 0.06, 1.2) }
  primitive rim = torus { center (9.95, 3.5, -1); rotation (0, 0, 90) deg; scale 1.2; tube 0.06 }
  display frame made_of wood
  display canvas made_of plastic_yellow
  display shelf made_of wood
  display vase made_of plastic_red
  display ball made_of gold
  display mirror made_of chrome
  display rim made_of wood
}

set studio {
  model studio_room
  model studio_cone at (3, 0, 4)
  model studio_wall_objects
  ground 0
  plan perspective height 22
  light studio_key = point { at (-6, 9, -12); intensity 0.8 }
  light studio_fill = infinite { direction (0.3, -1, 0.6); intensity 0.4 }
  background (0.1, 0.1, 0.15)
}

// The same room seen in a parallel plan (Fig 2.3, right): the cone is clear, the
// wall objects cover the floor's edge.
set studio_parallel {
  model studio_room
  model studio_cone at (3, 0, 4)
  model studio_wall_objects
  ground 0
  plan parallel height 22
  light studio_parallel_key = point { at (-6, 9, -12); intensity 0.8 }
  light studio_parallel_fill = infinite { direction (0.3, -1, 0.6); intensity 0.4 }
  background (0.1, 0.1, 0.15)
}
