// A light without 'NAME ='.
scene "t" { start 1; end 100 }
light point { at (0, 10, 0) }
