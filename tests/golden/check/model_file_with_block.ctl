// A model read from a file that also has a block.
scene "t" { start 1; end 100 }
model robot from "robot.mdl" {
  primitive body = sphere
}
