// 'nowarn' naming a warning that does not exist, with a suggestion.
scene "t" { start 1; end 100 }
material red { color (1, 0, 0) }
model robot {
  primitive body = sphere { scale 0.5 }
  display body made_of red
}
cast chief = robot { mass 40 }
track floor = polyline (0, 0) (10, 0)
path chief on floor { constant 10 frames for 5 nowarn sudden_hlt }
