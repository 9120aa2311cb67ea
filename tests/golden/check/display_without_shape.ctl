// A display with no shape at all.
scene "t" { start 1; end 100 }
material red { color (1, 0, 0) }
model robot {
  primitive head = sphere
  display made_of red
}
