// args: --object mian --frame 1
// A misspelt object name is an error with a suggestion.
scene "typo" { start 1; end 2 }
camera main { at (0, 2, -10) }
shots { main 1..2 }
