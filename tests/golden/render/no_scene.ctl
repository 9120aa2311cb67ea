// Rendering a file without a scene fails before any work: no frame is written.
material red { color (1, 0, 0) }
