// The thesis' robot head: its lighting model and camera are not used (a warning).
scene "t" { start 1; end 100 }
model head from "../../../stdlib/models/robot_head.mdl"
cast robot = head
