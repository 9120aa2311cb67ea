// An import of a file that does not exist.
import "materials.ctl"
scene "t" { start 1; end 100 }
