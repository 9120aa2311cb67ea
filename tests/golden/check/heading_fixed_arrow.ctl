// 'heading fixed' holds one heading: a '->' after it says to write the pan.
scene "t" { start 1; end 100 }
camera main {
  at (0, 1, -5)
  heading fixed -25deg -> 25deg frames 1..72
}
