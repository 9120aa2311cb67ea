// A model file whose first keyword is misspelt is still read as one: the error says
// which keyword was meant.
scene "t" { start 1; end 100 }
model robot from "lib/misspelt_first_keyword.mdl"
