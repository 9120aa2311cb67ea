// A colour that is not a vector.
scene "t" { start 1; end 100 }
material red { color red }
