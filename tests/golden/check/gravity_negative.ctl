// A negative gravity.
scene "t" { start 1; end 100 }
gravity -10 per frame2
