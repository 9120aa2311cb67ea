// A keyed change (with '->') without the frames it applies to.
scene "t" { start 1; end 100 }
light key = point { intensity 0 -> 1 }
