// A model with neither a block nor a file.
scene "t" { start 1; end 100 }
model robot
