// A value after the field ratio.
scene "t" { start 1; end 100; field 36:50 wide }
