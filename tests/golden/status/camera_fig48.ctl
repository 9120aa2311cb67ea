// args: --object main --frame 5
// Fig 4.8's read-out for a camera: a zoom in progress (interpolated, its start value the
// declared lens), a tilt held after its key, the screen at its default, a declared position.
scene "status" { start 1; end 10 }
camera main {
  at (4.6, 6.3, -24.6)
  lens 30deg
  zoom 60deg frames 3..7
  tilt -18.7deg frame 2
  heading point (0, 0) frames 1..10
}
shots { main 1..10 }
