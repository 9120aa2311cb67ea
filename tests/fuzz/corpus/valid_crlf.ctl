cast chief = robot {
  mass 40
}
label "crlf" // c
