// Fig 5.2: the effect of wind on a motion path (§5.3.2). A wind of force 5 blows from
// +x (heading 90deg) toward -x; the ball has a mass of 25 (below the wind's strength
// S = 2^5 - 1 = 31, so it is affected). Its track runs straight along +z; it
// accelerates from rest and then keeps a constant speed. The wind is applied after
// that motion: the ball leans downwind by S/mass = 1.24deg and drifts by s = at²/2
// with a = 0.01·S/mass, so its displacement from the track (x = 5) grows frame by
// frame. The ghost on the same path has a mass of 5000, above 4095: it is immune and
// marks the track. Compare their x.
// Run: ctl compile examples/fig5_2_wind_path.ctl -o fig5_2.table
// Run: ctl plot examples/fig5_2_wind_path.ctl --object blown,ghost --param x -o fig5_2.svg
import "stdlib/sets/studio.ctl"
import "stdlib/cast/ball.ctl"

scene "Fig 5.2: a wind-blown path" { number 52; start 1; end 30; width 320; set studio }

track straight = polyline (5, -8) (5, 9)

cast blown = ball { mass 25 }
cast ghost = beach_ball { mass 5000 }

// The scene shows the first 30 frames of the walk: the cut at its end is meant.
path blown on straight {
  accelerate 10 frames for 1.5
  constant to end nowarn path_cut_by_scene_end
}
path ghost follows blown

wind force 5 from 90deg

camera above { at (0, 22, -6); tilt -75deg; lens 55deg }
shots { above 1..30 }
