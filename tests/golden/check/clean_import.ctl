// Clean: materials and a model imported from lib/.
import "lib/materials.ctl"
scene "t" { start 1; end 100 }
model robot {
  primitive body = sphere
  display body made_of red
}
cast chief = robot
