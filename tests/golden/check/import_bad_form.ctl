// An import without a quoted file name.
import materials
scene "t" { start 1; end 100 }
