// A misspelt statement inside a block, with a suggestion.
scene "t" { start 1; end 100; fsp 25 }
