// tests/images: what the reference scenes share. A grey floor (the plane y <= 0), a key
// light above and to the left of the camera, and a camera 6 units in front of the
// origin looking along +z, a little down, at a subject standing on the floor about 1 high.
// Each scene declares `scene`, its subject and the set `stage` that places both.
material floor_grey { color (0.6, 0.6, 0.6) }
material red { color (0.9, 0.15, 0.1); reflection 0.4 }
material blue { color (0.1, 0.3, 0.9); reflection 0.4 }
material green { color (0.1, 0.75, 0.2); reflection 0.4 }
material yellow { color (0.95, 0.8, 0.1); reflection 0.4 }

model floor {
  primitive p = plane
  display p made_of floor_grey
}

camera front { at (0, 1.8, -6); tilt -10deg; lens 40deg }
light key = point { at (-4, 6, -5) }

render { samples 4 }
