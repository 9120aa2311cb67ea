// The Fig 4.10 summary: set, scene, frames, cameras, cast with cue and cut, lights, shots.
scene "summary" { number 3; start 1; end 40; width 320; set studio }
material red { color (1, 0, 0) }
model die {
  primitive d = cube
  display d made_of red
}
model glass {
  primitive t = cylinder
  display t made_of red
}
set studio {
  ground 0
  light sun = infinite { direction (0, -1, 1); intensity 0.8 }
}
cast dice = die { cue 1; cut 4 }
cast tumbler = glass { at (2, 0, 0); cue 4; cut 4 }
camera main { at (0, 3, -12) }
camera close { at (1, 1, -3) }
shots {
  main 1..20
  close 21..40
}
