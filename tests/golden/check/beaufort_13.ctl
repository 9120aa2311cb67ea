// A Beaufort force above 12.
scene "t" { start 1; end 100 }
wind force 13 from 90deg
