// A block whose '}' is missing at the end of the file.
scene "t" {
  start 1
  end 100
