// A circle track of radius 0.
scene "t" { start 1; end 100 }
track ring = circle center (0, 0) radius 0
