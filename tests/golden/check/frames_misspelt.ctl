// 'frams' for 'frames' in a keyed statement: did you mean.
scene "t" { start 1; end 100 }
camera main {
  at (0, 1, -5)
  tilt 0deg -> 10deg frams 1..20
}
