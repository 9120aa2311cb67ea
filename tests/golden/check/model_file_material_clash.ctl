// A model file's material of the same name as the script's, but different.
scene "t" { start 1; end 100 }
material red_metal { color (0.8, 0, 0) }
model ball from "lib/red_ball.mdl"
