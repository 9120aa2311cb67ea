// An error inside an imported file is reported there.
import "lib/broken_material.ctl"
scene "t" { start 1; end 100 }
