// A path using the mass facility for an object with no mass.
scene "t" { start 1; end 100 }
material red { color (1, 0, 0) }
model robot {
  primitive body = sphere { scale 0.5 }
  display body made_of red
}
cast chief = robot
track floor = polyline (0, 0) (10, 0)
path chief on floor {
  mass
  accelerate 10 frames
}
