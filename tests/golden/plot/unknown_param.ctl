// args: --object leader --param hieght -o -
// A misspelt parameter: a usage error that suggests the nearest one and lists them all.
scene "typo" { number 7; start 1; end 4; width 160 }
material grey { color (0.5, 0.5, 0.5) }
model ball {
  primitive b = sphere { scale 0.5 }
  display b made_of grey
}
cast leader = ball
