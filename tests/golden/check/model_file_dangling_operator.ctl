// A model file whose DISPLAY ends with an operator and no operand follows.
scene "t" { start 1; end 100 }
model robot from "lib/dangling_operator.mdl"
