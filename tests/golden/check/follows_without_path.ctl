// A path following an object that has no path.
scene "t" { start 1; end 100 }
material red { color (1, 0, 0) }
model robot {
  primitive body = sphere { scale 0.5 }
  display body made_of red
}
cast chief = robot { mass 40 }
cast blue = robot
path blue follows chief lag 10 frames
