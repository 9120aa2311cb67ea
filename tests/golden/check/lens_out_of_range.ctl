// A lens angle out of range.
scene "t" { start 1; end 100 }
camera main { lens 5deg }
