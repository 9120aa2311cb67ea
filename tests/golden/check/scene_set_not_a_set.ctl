// A scene whose 'set' names a model.
scene "t" { start 1; end 100; set robot }
material red { color (1, 0, 0) }
model robot {
  primitive body = sphere { scale 0.5 }
  display body made_of red
}
