// A robot's eyes go black to white (§5.4.3 i), it switches pose cycle (§2.4.2) and grows;
// it is cued at frame 2 and cut after 7 (§4.5); one light fades in, another fades out
// (§4.2.5).
scene "wake" { start 1; end 8 }
material metal { color (0.5, 0.5, 0.5) }
material eyes { color (0, 0, 0) }
model body {
  primitive b = cylinder { scale (0.4, 1, 0.4) }
  display b made_of metal
}
model body2 {
  primitive b = cylinder { scale (0.4, 0.9, 0.4) }
  display b made_of metal
}
cast robot = body {
  cycle rest = body
  cycle roll = body body2
  pose roll frames 4..8
  color eyes (1, 1, 1) faired frames 3..6
  scale 2 frames 5..8
  cue 2
  cut 7
}
camera main { at (0, 2, -10) }
light key = point { at (-8, 10, -21); intensity 0.8; fade in frames 2..5 }
light fill = point { at (8, 10, -21); fade out faired frames 5..8 }
shots { main 1..8 }
