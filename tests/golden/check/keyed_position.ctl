// A position is not keyed (things move along tracks, §3.3): the error says what to write.
scene "k" { start 1; end 10 }
camera main { at (0, 3, -12) -> (0, 3, -6) frames 1..10 }
