// Fig 5.4: a child's toy after it has been made to stagger (§5.3.3). Pushed over to
// 25deg at frame 10, the toy rocks four times about the centre of its round base and
// comes to rest at frame 50. The extremes alternate sides and shrink linearly
// (25, 18.75, 12.5, 6.25deg); each swing takes fewer frames than the one before (the
// deceleration function allocates them), and each is interpolated with the
// acceleration function, so it comes out of an extreme slowly and snaps into the next.
// Look at the rotation column, frames 10..50.
// Run: ctl compile examples/fig5_4_toy_stagger.ctl -o fig5_4.table
import "stdlib/sets/studio.ctl"
import "stdlib/cast/toy.ctl"

scene "Fig 5.4: the staggering toy" { number 54; start 1; end 60; width 320; set studio }

cast toy = rocking_toy { at (0, 0, 2); pivot (0, 0.5, 0); stagger 4 swings 25deg frames 10..50 }

camera front { at (0, 1.5, -8); tilt -2deg; lens 35deg }
shots { front 1..60 }
