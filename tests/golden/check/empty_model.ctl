// A model that displays nothing.
scene "t" { start 1; end 100 }
model robot {
  primitive body = sphere
}
