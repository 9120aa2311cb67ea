// A field ratio with a zero.
scene "t" { start 1; end 100; field 0:50 }
