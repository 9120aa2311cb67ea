// Height keys (§4.2.1, §5.3.4): a fall from rest under g = 10 that lands early (the
// shorter last step; the residual frames hold on the ground), the same fall with air
// resistance 0.5 (half the displacement), and a throw solved to land at frame 9.
scene "drop" { start 1; end 9; set floor }
material red { color (1, 0, 0) }
model ball {
  primitive b = sphere { scale 0.5 }
  display b made_of red
}
set floor {
  ground 0
}
cast stone = ball { at (0, 200, 0); height 0 gravity frames 1..9 }
cast feather = ball { at (2, 200, 0); air_resistance 0.5; height 0 gravity frames 1..9 }
cast toss = ball { at (4, 0, 0); height 0 throw frames 1..9 }
camera main { at (0, 100, -400); lens 30deg }
gravity 10 per frame2
shots { main 1..9 }
