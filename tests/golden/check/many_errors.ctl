// Many mistakes in one script: each is reported once, in the order the checks run.
scene "x" { number 1; start 1; end 100; fsp 25 }
material red { color (1, 0, 0); surface 2 }
cast chief = robt { mass -4 }
camera main { lens 5deg; zoom 30 frames 1..10; heading track key frames 1..10 }
light key = point { intensity 0 -> 1 frames 1..200 }
track t = bspline (0, 0)
path chief on floor { accelerate 10 frames }
shots { main 1..50; key 40..60 }
wind force 13 from 90deg
material red {}
