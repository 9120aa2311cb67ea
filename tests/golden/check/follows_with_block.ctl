// A following path with its own segments.
scene "t" { start 1; end 100 }
material red { color (1, 0, 0) }
model robot {
  primitive body = sphere { scale 0.5 }
  display body made_of red
}
cast chief = robot { mass 40 }
cast blue = robot
track floor = polyline (0, 0) (10, 0)
path chief on floor { constant 10 frames for 5 }
path blue follows chief { constant 10 frames for 5 }
