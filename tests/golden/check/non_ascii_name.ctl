// A name with a letter outside ASCII: names are ASCII letters, digits and _.
scene "t" { start 1; end 100 }
camera caméra { at (0, 1, -5) }
