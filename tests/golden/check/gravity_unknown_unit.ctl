// Gravity in a unit that does not exist.
scene "t" { start 1; end 100 }
gravity 10 per s
