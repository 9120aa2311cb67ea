// The thesis' robot head read from its Appendix A description: the model and its
// materials, and the file's lights as the set's own (§4.5: used when the script
// defines none). The file's camera fields are not used: a warning.
scene "head" { start 1; end 4; set studio }
model head from "../../../stdlib/models/robot_head.mdl"
set studio {
  model head
  lights from "../../../stdlib/models/robot_head.mdl"
}
cast robot = head { at (0, 0, 0) }
camera main { at (0, 1, -6) }
shots { main 1..4 }
