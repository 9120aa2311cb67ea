// A freehand track marked closed.
scene "t" { start 1; end 100 }
track floor = freehand (0, 0) (10, 0) (10, 10) closed
