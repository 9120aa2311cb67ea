// A scene using a set that does not exist, with a suggestion.
scene "t" { start 1; end 100; set stuido }
material red { color (1, 0, 0) }
model robot {
  primitive body = sphere { scale 0.5 }
  display body made_of red
}
set studio { model robot }
