// A statement with its value missing.
scene "t" { start 1; end }
