// A fraction where a whole number is expected.
scene "t" { start 1.5; end 100 }
