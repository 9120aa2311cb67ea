// A misspelt top-level statement, with a suggestion.
scene "t" { start 1; end 100 }
camra main { at (0, 2, -10) }
