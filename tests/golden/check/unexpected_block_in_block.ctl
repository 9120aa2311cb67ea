// A block on a statement that takes none.
scene "t" {
  start 1
  end 100
  fps 25 {}
}
