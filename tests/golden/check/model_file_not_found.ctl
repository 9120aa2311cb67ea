// A model file that does not exist.
scene "t" { start 1; end 100 }
model robot from "lib/no_such_model.mdl"
