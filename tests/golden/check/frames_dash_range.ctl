// "frames 1-20" (which ctl fmt lays out as "1 -20") is frame 1 and the number -20: the hint is 1..20.
scene "t" { start 1; end 100 }
camera main {
  at (0, 1, -5)
  tilt 0deg -> 10deg frames 1 -20
}
