// A colour component outside 0..1.
scene "t" { start 1; end 100 }
material red { color (2, 0, 0) }
