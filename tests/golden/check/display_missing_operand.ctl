// A display expression that ends after an operator.
scene "t" { start 1; end 100 }
material red { color (1, 0, 0) }
model robot {
  primitive body = sphere
  display body -
}
