// 'cv' on a track that is not a B-spline.
scene "t" { start 1; end 100 }
track floor = polyline (0, 0) (10, 0) { cv 1 (5, 5) }
