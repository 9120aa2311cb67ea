// A shot beyond the scene's end.
scene "t" { start 1; end 100 }
camera main { at (0, 2, -10) }
shots { main 1..120 }
