// A shot of a camera that does not exist, with a suggestion.
scene "t" { start 1; end 100 }
camera main { at (0, 2, -10) }
shots { mian 1..100 }
