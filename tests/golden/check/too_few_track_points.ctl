// A B-spline track with one point.
scene "t" { start 1; end 100 }
track floor = bspline (0, 0)
