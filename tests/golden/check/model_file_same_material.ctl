// Clean: a model file's material identical to the script's is the same material.
scene "t" { start 1; end 100 }
material red_metal { color (1, 0, 0) }
model ball from "lib/red_ball.mdl"
cast chief = ball
