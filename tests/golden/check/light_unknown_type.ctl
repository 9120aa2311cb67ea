// A light of a type that does not exist.
scene "t" { start 1; end 100 }
light sun = infinte { direction (0, -1, 0) }
