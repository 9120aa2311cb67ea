// A display whose shape ends with an operator, just before 'made_of'.
scene "t" { start 1; end 100 }
material red { color (1, 0, 0) }
model robot {
  primitive head = sphere
  display head - made_of red
}
