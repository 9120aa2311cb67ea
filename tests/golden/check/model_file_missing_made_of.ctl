// A model file whose last DISPLAY has no MADE_OF.
scene "t" { start 1; end 100 }
model robot from "lib/missing_made_of.mdl"
