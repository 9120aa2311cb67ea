// A stagger beyond the scene's end.
scene "t" { start 1; end 100 }
camera main { stagger 4 swings 3deg frames 90..120 }
