// 'heading pan A -> B' is a pan with its start given (as 'heading A -> B'): it checks.
scene "t" { start 1; end 100 }
camera main {
  at (0, 1, -5)
  heading pan -25deg -> 25deg faired frames 1..72
}
