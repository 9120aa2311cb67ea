// A light intensity above 1.
scene "t" { start 1; end 100 }
light key = point { intensity 2 }
