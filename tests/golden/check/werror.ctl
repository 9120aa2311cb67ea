// args: --Werror
// --Werror turns the shot-gap warning into an error (exit 1).
scene "t" { start 1; end 100 }
camera main { at (0, 2, -10) }
camera side { at (10, 2, 0) }
shots { main 1..40; side 51..100 }
