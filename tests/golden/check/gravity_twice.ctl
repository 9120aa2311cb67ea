// Gravity given twice.
scene "t" { start 1; end 100 }
gravity 10 per frame2
gravity 9.8 per s2
