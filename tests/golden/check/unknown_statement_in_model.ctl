// A misspelt 'primitive' (the display that names it is not reported too).
scene "t" { start 1; end 100 }
material red { color (1, 0, 0) }
model robot {
  primtive body = sphere { scale 0.5 }
  display body made_of red
}
