// A file without a scene (a library) cannot be compiled: the error says what to add.
material red { color (1, 0, 0) }
