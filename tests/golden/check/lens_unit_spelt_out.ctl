// An angle's unit spelt out: the unit is 'deg'.
scene "t" { start 1; end 100 }
camera main {
  at (0, 1, -5)
  lens 40 degrees
}
