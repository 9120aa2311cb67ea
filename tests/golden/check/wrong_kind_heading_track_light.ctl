// 'heading track' naming a light instead of a cast member.
scene "t" { start 1; end 100 }
material red { color (1, 0, 0) }
model robot {
  primitive body = sphere { scale 0.5 }
  display body made_of red
}
light key = point { at (0, 10, 0) }
camera main { heading track key frames 1..100 }
