// A property given twice in one block.
scene "t" { start 1; end 100; fps 25; fps 30 }
