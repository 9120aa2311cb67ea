// Clean: the smallest script, a scene alone.
scene "t" { start 1; end 100 }
