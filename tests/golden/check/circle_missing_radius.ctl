// A circle track without its radius.
scene "t" { start 1; end 100 }
track ring = circle center (0, 0)
