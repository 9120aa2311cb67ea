// A model file whose DISPLAY names a primitive it does not define.
scene "t" { start 1; end 100 }
model robot from "lib/unknown_primitive.mdl"
