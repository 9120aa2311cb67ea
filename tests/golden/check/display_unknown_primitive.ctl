// A display of a primitive the model does not have, with a suggestion.
scene "t" { start 1; end 100 }
material red { color (1, 0, 0) }
model robot {
  primitive head = sphere { scale 0.5 }
  primitive eye = sphere { scale 0.1 }
  display heda - eye made_of red
}
