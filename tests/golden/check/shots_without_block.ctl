// 'shots' without a block.
scene "t" { start 1; end 100 }
camera main { at (0, 2, -10) }
shots main 1..100
