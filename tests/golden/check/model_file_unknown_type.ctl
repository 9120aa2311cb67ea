// A model file with a primitive type that does not exist (BALL).
scene "t" { start 1; end 100 }
model robot from "lib/unknown_type.mdl"
