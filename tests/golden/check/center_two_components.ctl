// A primitive centre with two components.
scene "t" { start 1; end 100 }
material red { color (1, 0, 0) }
model robot {
  primitive body = sphere { center (0, 1) }
  display body made_of red
}
