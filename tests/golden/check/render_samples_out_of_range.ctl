// Samples per pixel out of range.
scene "t" { start 1; end 100 }
render { samples 0 }
