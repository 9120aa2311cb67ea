// An image width out of range.
scene "t" { start 1; end 100; width 4 }
