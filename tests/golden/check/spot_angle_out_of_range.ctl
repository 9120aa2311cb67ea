// A spot angle out of range.
scene "t" { start 1; end 100 }
light spot = spot { angle 180deg }
