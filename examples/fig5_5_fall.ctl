// Fig 5.5: an object falling under gravity (§5.3.4). The die (dropped) is let go from rest 6
// units up at frame 5 and falls with s = ut + gt²/2, g = 20 units per s² (in the stdlib
// sets one unit is about half a metre: this is the earth's gravity). Each step is
// longer than the last until it reaches the ground: the frame that would pass the
// ground is put on it, so the last step is shorter — the "crash". The frames left in
// the key after the impact are ignored (it lies on the floor). The camera shakes as it
// lands (a stagger of the view point, §5.4.3 v). Look at the height graph.
// Run: ctl compile examples/fig5_5_fall.ctl -o fig5_5.table
// Run: ctl plot examples/fig5_5_fall.ctl --object dropped --param height -o fig5_5.svg
// Run: ctl plot examples/fig5_5_fall.ctl --object dropped --param speed -o fig5_5_speed.svg
import "stdlib/sets/studio.ctl"
import "stdlib/cast/dice.ctl"

scene "Fig 5.5: a falling object" { number 55; start 1; end 45; width 320; set studio }

gravity 20 per s2

cast dropped = die { at (0, 6, 2); height 0 gravity frames 5..40 }

camera front {
  at (0, 3, -10)
  tilt 5deg
  lens 50deg
  stagger view 3 swings 2deg frames 25..33
}
shots { front 1..45 }
