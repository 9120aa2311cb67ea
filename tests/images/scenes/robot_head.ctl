// The thesis' Appendix A robot head, imported from its model file with its own lights:
// a red helmet whose visor opening shows a white face with two black eyes, on black.
scene "robot head" { end 1; width 64; field 3:4; set head_set }

model head from "stdlib/models/robot_head.mdl"

set head_set {
  model head
  lights from "stdlib/models/robot_head.mdl"
}

camera front { at (0, 1.55, -2.9); tilt -6deg; lens 40deg }

render { samples 4 }
