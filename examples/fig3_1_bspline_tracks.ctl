// Figs 3.1 and 3.2: an open and a closed B-spline track through the same five points
// (§3.2.2). The open track starts at the first point and ends at the last; the closed
// one adds the extra segment from the last point back to the first, so pacman on it
// comes home. Both curves pass through every point drawn: the control vertices are
// solved, not the points themselves. Look at the x/z graphs (or, later, the plan view).
// Run: ctl compile examples/fig3_1_bspline_tracks.ctl -o fig3_1.table
// Run: ctl plot examples/fig3_1_bspline_tracks.ctl --object open_pac,closed_pac --param x -o fig3_1_x.svg
// Run: ctl plot examples/fig3_1_bspline_tracks.ctl --object open_pac,closed_pac --param z -o fig3_1_z.svg
import "stdlib/sets/studio.ctl"
import "stdlib/cast/pacman.ctl"

scene "Figs 3.1 and 3.2: B-spline tracks" { number 31; start 1; end 120; width 320; set studio }

track open_track = bspline (-7, -6) (-4, 4) (2, 7) (7, 1) (3, -6)
track closed_track = bspline (-7, -6) (-4, 4) (2, 7) (7, 1) (3, -6) closed

cast open_pac = pac0 { cycle chomp = pac0 pac1 pac2 pac1; scale 0.5; heading tangent frames 1..120 }
cast closed_pac = pac0 { cycle chomp = pac0 pac1 pac2 pac1; scale 0.5; heading tangent frames 1..120 }

// Each pacman eases along the whole of its track in 110 frames, then holds.
path open_pac on open_track { ease 110 frames to end }
path closed_pac on closed_track { ease 110 frames to end }

camera overhead { at (0, 24, -12); tilt -60deg; lens 50deg }
shots { overhead 1..120 }
