// A file that imports itself through another.
import "lib/import_cycle_b.ctl"
scene "t" { start 1; end 100 }
