// 'frames' with no range after it.
scene "t" { start 1; end 100 }
light key = point { intensity 0 -> 1 frames }
