// A frame range that runs backwards.
scene "t" { start 1; end 100 }
light key = point { intensity 0 -> 1 frames 50..10 }
