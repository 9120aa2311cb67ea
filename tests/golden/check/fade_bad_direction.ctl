// 'fade' with neither 'in' nor 'out'.
scene "t" { start 1; end 100 }
light key = point { fade up frames 1..10 }
