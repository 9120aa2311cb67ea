// A frame range with a fraction in it.
scene "t" { start 1; end 100 }
light key = point { intensity 0 -> 1 frames 1..2.5 }
