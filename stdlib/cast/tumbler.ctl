// A tumbler: a drinking glass, open at the top, with a thick base — the cup the dice
// are shaken in (stdlib/cast/dice.ctl). 1 high, 0.4 in radius, standing on y = 0.
// Made of glass: a ray-traced tumbler refracts what is behind it.
import "stdlib/materials.ctl"

model tumbler {
  primitive outer = cylinder { center (0, 0.5, 0); scale (0.4, 1, 0.4) }
  primitive inner = cylinder { center (0, 0.58, 0); scale (0.36, 1, 0.36) }
  primitive lip = torus { center (0, 1, 0); scale 0.38; tube 0.05 }
  display outer - inner + lip made_of glass
}

// The tumbler upside down, as it is lifted off the dice.
model tumbler_upturned {
  primitive outer = cylinder { center (0, 0.5, 0); scale (0.4, 1, 0.4) }
  primitive inner = cylinder { center (0, 0.42, 0); scale (0.36, 1, 0.36) }
  primitive lip = torus { center (0, 0, 0); scale 0.38; tube 0.05 }
  display outer - inner + lip made_of glass
}
