// Brackets nested deeper than the parser allows.
scene "t" { start 1; end 100 }
cast chief = robot { at ((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((( }
