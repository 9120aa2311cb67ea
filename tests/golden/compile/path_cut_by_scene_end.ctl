// args: --Werror
// A path whose motion goes on after the scene's end is cut there: a warning with the frame,
// where the object is then and how much of the way is left.
scene "cut" { start 1; end 12 }
material red { color (1, 0, 0) }
model ball {
  primitive b = sphere { scale 0.5 }
  display b made_of red
}
cast chief = ball
track line = polyline (0, 0) (40, 0)
path chief on line {
  accelerate 10 frames for 5
  constant 10 frames
}
