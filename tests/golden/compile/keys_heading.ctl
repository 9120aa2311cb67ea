// Heading modes (§4.2.2) and the camera's tilt, zoom and screen (§4.2.3, §4.2.4): a
// camera points at a spot, then tracks the runner; the runner follows its path tangent
// with a 90deg offset, then pans; a spot light revolves; keys chain by the one rule.
scene "turns" { start 1; end 9 }
material red { color (1, 0, 0) }
model ball {
  primitive b = sphere { scale 0.5 }
  display b made_of red
}
cast runner = ball {
  heading tangent offset 90deg frames 1..5
  heading pan 0deg frames 5..9
}
track line = polyline (0, 0) (8, 8)
path runner on line {
  constant 8 frames for 8 nowarn constant_from_rest
}
camera main {
  at (0, 2, -10)
  heading point (0, 0) frames 1..4
  heading track runner frames 5..9
  tilt -10deg -> 10deg linear frames 1..9
  zoom 50deg frames 3..7
  screen 90deg frame 9
}
light spot = spot {
  at (0, 5, 0)
  heading revolve 180deg anticlockwise frames 1..9
}
shots { main 1..9 }
