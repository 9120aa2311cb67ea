// Clean: a set takes the lighting model of a model file (lights and BCOLOR).
scene "t" { start 1; end 100 }
model ball from "lib/red_ball.mdl"
set studio {
  model ball
  lights from "lib/lights_only.mdl"
}
