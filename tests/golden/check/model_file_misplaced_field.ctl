// A model file with a material field (SURFACE) inside a PRIMITIVE.
scene "t" { start 1; end 100 }
model robot from "lib/misplaced_field.mdl"
