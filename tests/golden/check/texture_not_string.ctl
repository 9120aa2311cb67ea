// A texture file name without quotes.
scene "t" { start 1; end 100 }
material wood { color (1, 1, 1); texture wood }
