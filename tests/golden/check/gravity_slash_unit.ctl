// Gravity written with a '/' unit: units are words ('per s2', 'per frame2').
scene "t" { start 1; end 100 }
gravity 9.8 m/s2
