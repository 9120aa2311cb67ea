// Helper for clean_import and clean_include_dir: two materials.
material red { color (1, 0, 0) }
material black { color (0, 0, 0) }
