// Two shots that overlap (a warning, exit 0).
scene "t" { start 1; end 100 }
camera main { at (0, 2, -10) }
camera side { at (10, 2, 0) }
shots { main 1..60; side 50..100 }
