// A circle track without its centre.
scene "t" { start 1; end 100 }
track ring = circle radius 5
