// docs/limits.md: frame numbers go up to 10000000; a one-frame scene there checks clean,
// and so does the deepest ray depth, 64.
scene "t" { start 10000000; end 10000000 }
render { max_depth 64 }
