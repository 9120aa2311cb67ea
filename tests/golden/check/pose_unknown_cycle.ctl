// A pose key naming a cycle the cast member does not have.
scene "t" { start 1; end 100 }
material red { color (1, 0, 0) }
model robot {
  primitive body = sphere { scale 0.5 }
  display body made_of red
}
cast chief = robot {
  cycle walk = robot
  pose wlak frames 1..20
}
