// A refraction index below 1.
scene "t" { start 1; end 100 }
material glass { color (1, 1, 1); refraction 0.5 }
