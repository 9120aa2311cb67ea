// Fig 5.6: gravity and air resistance (§5.3.4). Two balls are thrown up and fall back
// under the same gravity, in the same 36 frames: on the left air resistance 0, on the
// right 0.5, which scales gravity's pull by (1 - ar). The throw solves each ball's
// upward speed so that it is back on the floor at frame 40; with half the pull the
// right-hand ball rises and falls half as far at every frame (its peak is half as
// high). Plot their heights.
// Run: ctl compile examples/fig5_6_air_resistance.ctl -o fig5_6.table
// Run: ctl plot examples/fig5_6_air_resistance.ctl --object left,right --param height -o fig5_6.svg
import "stdlib/sets/studio.ctl"
import "stdlib/cast/ball.ctl"

scene "Fig 5.6: gravity and air resistance" { number 56; start 1; end 45; width 320; set studio }

gravity 20 per s2

cast left = ball { at (-2, 0, 2); air_resistance 0; height 0 throw frames 4..40 }
cast right = beach_ball { at (2, 0, 2); air_resistance 0.5; height 0 throw frames 4..40 }

camera front { at (0, 3.5, -12); tilt 5deg; lens 45deg }
shots { front 1..45 }
