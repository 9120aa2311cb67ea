// "frames 1-20" is frame 1 and the number -20: the hint is 1..20 (ctl fmt rewrites it so;
// this file is named .in.ctl, as fmt inputs are, to keep it as an animator writes it).
scene "t" { start 1; end 100 }
camera main {
  at (0, 1, -5)
  tilt 0deg -> 10deg frames 1-20
}
