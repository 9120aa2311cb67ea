// docs/limits.md: one frame past the limit of 200000 frames a scene (issue 17: `end
// 10000000` passed the checker, and compiling it passed 7 GB).
scene "t" { start 5; end 200005 }
