// A stagger axis of (0, 0, 0).
scene "t" { start 1; end 100 }
material red { color (1, 0, 0) }
model robot {
  primitive body = sphere { scale 0.5 }
  display body made_of red
}
cast chief = robot { stagger 4 swings 3deg about (0, 0, 0) frames 10..20 }
