// args: -I lib
// Clean: an import found through -I.
import "materials.ctl"
scene "t" { start 1; end 100 }
model robot {
  primitive body = sphere
  display body made_of red
}
