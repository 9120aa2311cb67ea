// An angle without a unit.
scene "t" { start 1; end 100 }
camera main { lens 45 }
