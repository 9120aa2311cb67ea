// A shot of a light.
scene "t" { start 1; end 100 }
camera main { at (0, 2, -10) }
light key = point { at (0, 10, 0) }
shots { main 1..50; key 51..100 }
