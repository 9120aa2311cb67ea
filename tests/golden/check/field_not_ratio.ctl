// 'field' without a ratio.
scene "t" { start 1; end 100; field 36 }
