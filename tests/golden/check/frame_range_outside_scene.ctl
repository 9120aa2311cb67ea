// Keyed frames beyond the scene's end.
scene "t" { start 1; end 100 }
light key = point { intensity 0 -> 1 frames 1..200 }
