// A track point with three components.
scene "t" { start 1; end 100 }
track floor = polyline (0, 0) (10, 0, 5)
