// A squash factor out of range.
scene "t" { start 1; end 100 }
material red { color (1, 0, 0) }
model robot {
  primitive body = sphere { scale 0.5 }
  display body made_of red
}
cast chief = robot { squash 0.5 -> 30 frames 1..10 }
