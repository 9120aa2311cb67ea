// A frame rate out of range.
scene "t" { start 1; end 100; fps 5000 }
