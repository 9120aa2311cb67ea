// A track without 'NAME ='.
scene "t" { start 1; end 100 }
track polyline (0, 0) (10, 0)
