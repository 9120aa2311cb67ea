// docs/limits.md: one past the largest frame number and the deepest ray depth.
scene "t" { start 1; end 10000001 }
render { max_depth 65 }
