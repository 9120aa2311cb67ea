// A model file whose light type is neither 1 (point) nor 0 (infinite).
scene "t" { start 1; end 100 }
set studio { lights from "lib/out_of_range.mdl" }
