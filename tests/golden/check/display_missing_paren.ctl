// A display expression with a ')' missing.
scene "t" { start 1; end 100 }
material red { color (1, 0, 0) }
model robot {
  primitive head = sphere
  primitive eye = sphere { scale 0.1 }
  display (head - eye made_of red
}
