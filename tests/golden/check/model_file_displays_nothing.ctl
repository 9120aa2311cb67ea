// A model read from a file that holds only a lighting model.
scene "t" { start 1; end 100 }
model robot from "lib/lights_only.mdl"
