// A model file whose MADE_OF names a material it does not define.
scene "t" { start 1; end 100 }
model robot from "lib/unknown_material.mdl"
