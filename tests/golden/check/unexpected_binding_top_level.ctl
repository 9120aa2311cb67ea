// A 'name =' binding on a top-level statement that takes none.
scene "t" { start 1; end 100 }
camera main = camera { at (0, 2, -10) }
