// A lens angle in radians that is out of range.
scene "t" { start 1; end 100 }
camera main { lens 3 rad }
