// 'heading revolve' without a direction.
scene "t" { start 1; end 100 }
material red { color (1, 0, 0) }
model robot {
  primitive body = sphere { scale 0.5 }
  display body made_of red
}
camera main { heading revolve 90deg frames 1..100 }
