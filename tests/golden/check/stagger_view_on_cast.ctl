// 'stagger view' on a cast member (only cameras have a view point).
scene "t" { start 1; end 100 }
material red { color (1, 0, 0) }
model robot {
  primitive body = sphere { scale 0.5 }
  display body made_of red
}
cast chief = robot { stagger view 4 swings 3deg frames 10..20 }
