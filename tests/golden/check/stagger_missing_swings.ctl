// 'stagger' without the word 'swings'.
scene "t" { start 1; end 100 }
camera main { stagger 4 3deg frames 10..20 }
