// An escape sequence that strings do not have.
scene "robot\q" { start 1; end 100 }
