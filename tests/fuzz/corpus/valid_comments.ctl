// leading comment

// after a blank line
cast chief = robot { // after the brace
  mass 40  // trailing
  // before the close
}
// at the end
