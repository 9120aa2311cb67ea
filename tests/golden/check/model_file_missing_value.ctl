// A model file whose COLOR has two of its three numbers.
scene "t" { start 1; end 100 }
model robot from "lib/missing_value.mdl"
