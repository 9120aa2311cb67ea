// args: --diagnostics-format=json
// --diagnostics-format=json: an error with a note, as JSON.
scene "t" { start 1; end 100 }
material red { color (1, 0, 0) }
material red { color (0, 1, 0) }
