// A material with no name.
scene "t" { start 1; end 100 }
material { color (1, 0, 0) }
