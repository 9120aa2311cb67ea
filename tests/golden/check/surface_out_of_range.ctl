// A material property outside 0..1.
scene "t" { start 1; end 100 }
material red { color (1, 0, 0); surface 2 }
