// A model file with a material name in two words, as the thesis' scan spaces it.
scene "t" { start 1; end 100 }
model robot from "lib/spaced_name.mdl"
