// Gravity without 'per frame2' or 'per s2'.
scene "t" { start 1; end 100 }
gravity 10
