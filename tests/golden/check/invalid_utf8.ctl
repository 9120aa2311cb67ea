// A byte that is not UTF-8 (Latin-1 \xe9) in a comment.
scene "t" { start 1; end 100 }
// café scene
