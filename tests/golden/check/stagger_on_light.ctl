// 'stagger' in a light, which cannot stagger.
scene "t" { start 1; end 100 }
light key = point { stagger 4 swings 3deg frames 10..20 }
