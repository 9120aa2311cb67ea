// A model file that defines one primitive name twice.
scene "t" { start 1; end 100 }
model robot from "lib/duplicate_name.mdl"
