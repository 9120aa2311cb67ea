// A word where a number is expected.
scene "t" { start one; end 100 }
