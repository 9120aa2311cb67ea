// A value left over after a complete statement.
scene "t" { start 1; end 100; fps 25 30 }
