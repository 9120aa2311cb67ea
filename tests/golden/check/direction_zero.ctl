// A light direction of (0, 0, 0).
scene "t" { start 1; end 100 }
light sun = infinite { direction (0, 0, 0) }
