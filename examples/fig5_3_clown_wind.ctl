// Fig 5.3: the effect of a wind on the clown (§5.3.2). An otherwise stationary clown
// of mass 12 is caught by a gust of force 6 (strength 63) from +x, frames 5..20. He
// leans downwind, to -x, by 63/12 = 5.25deg, reached over a 12-frame ramp, faired
// (3.4a), and is pushed along by a = 0.01·63/12 units per frame². When the gust dies
// he stays where he was blown and straightens up over the same ramp. Look at the
// rotation column (the wind's tilt) and at x.
// Run: ctl compile examples/fig5_3_clown_wind.ctl -o fig5_3.table
// Run: ctl plot examples/fig5_3_clown_wind.ctl --object coco --param x -o fig5_3.svg
import "stdlib/sets/studio.ctl"
import "stdlib/cast/clown.ctl"

scene "Fig 5.3: the clown in the wind" { number 53; start 1; end 40; width 320; set studio }

cast coco = clown { at (5, 0, 2); mass 12 }

wind force 6 from 90deg ramp 12 frames frames 5..20

camera front { at (1, 2.5, -12); tilt -3deg; lens 40deg }
shots { front 1..40 }
