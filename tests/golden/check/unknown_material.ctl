// A display made of a material that does not exist, with a suggestion.
scene "t" { start 1; end 100 }
material red { color (1, 0, 0) }
model robot {
  primitive body = sphere
  display body made_of rde
}
