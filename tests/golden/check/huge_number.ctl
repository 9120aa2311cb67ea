// A number too large to represent.
scene "t" { start 1; end 100 }
gravity 1e999 per frame2
