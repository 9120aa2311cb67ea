// A tilt beyond straight down.
scene "t" { start 1; end 100 }
camera main { tilt -100deg }
