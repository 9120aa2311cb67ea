// A rotation without 'deg'.
scene "t" { start 1; end 100 }
material red { color (1, 0, 0) }
model robot {
  primitive body = cube { rotation (0, 45, 0) }
  display body made_of red
}
