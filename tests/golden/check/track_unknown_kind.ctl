// A track of a kind that does not exist.
scene "t" { start 1; end 100 }
track floor = spline (0, 0) (10, 0)
