// args: --object ball --frame 9
// SPEC §7's one rule: the second height key starts from the nearest preceding keyed frame
// (frame 5), the ball being held there in between.
scene "chain" { start 1; end 10 }
material red { color (1, 0, 0) }
model sphere1 {
  primitive b = sphere { scale 0.5 }
  display b made_of red
}
cast ball = sphere1 {
  at (0, 1, 0)
  height 3 faired frames 1..5
  height 0 linear frames 8..10
}
camera main { at (0, 2, -10) }
shots { main 1..10 }
