// A top-level statement that is not close to any word.
scene "t" { start 1; end 100 }
teleport chief
