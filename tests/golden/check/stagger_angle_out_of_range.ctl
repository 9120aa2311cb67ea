// A stagger swing angle above 90deg.
scene "t" { start 1; end 100 }
camera main { stagger 4 swings 120deg frames 10..20 }
