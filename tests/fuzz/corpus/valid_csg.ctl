model head {
  display head2 * (head - head5) - head3
  display a + b * c - d
  display ((a)) with smooth 2
  display (a + b) * (c - (d * e))
}
