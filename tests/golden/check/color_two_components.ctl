// A colour with two components.
scene "t" { start 1; end 100 }
material red { color (1, 0) }
