// A model file with the letter O in a number (1.O).
scene "t" { start 1; end 100 }
model robot from "lib/bad_number.mdl"
