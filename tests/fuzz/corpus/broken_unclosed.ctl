cast chief = robot {
  mass 40
  arm {
    joint (1, 2
