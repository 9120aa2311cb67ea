// args: --object leadr --param distance -o -
// A misspelt object name: a usage error that suggests the nearest name.
scene "typo" { number 7; start 1; end 4; width 160 }
material grey { color (0.5, 0.5, 0.5) }
model ball {
  primitive b = sphere { scale 0.5 }
  display b made_of grey
}
cast leader = ball
