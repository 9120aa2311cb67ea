// One statement per value kind.
light key = spot
mass 40
offset -2.5
scale 1e3 2.5E-2 .5
frames 1..24
aspect 16:9
opacity 80%
label "chief \"the robot\" says\n\thello\\"
position (1, -2, 3.5)
path a -> b -> c
style smooth
