// Helper for import_error_in_library: a material with a mistake.
material rust { color (0.5, 0.2, 0); surface 3 }
