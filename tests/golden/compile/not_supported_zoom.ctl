// A construct that checks but that the planner does not place yet is an error, never ignored.
scene "zoom" { start 1; end 20 }
camera main {
  at (0, 2, -10)
  zoom 30deg -> 50deg faired frames 1..20
}
