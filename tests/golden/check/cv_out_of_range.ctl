// 'cv' naming a control vertex the track does not have.
scene "t" { start 1; end 100 }
track floor = bspline (0, 0) (10, 0) { cv 7 (5, 5) }
