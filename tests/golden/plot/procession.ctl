// args: --object leader,follower,main -o -
// Distance against time (Figs 3.7, 3.9): the leader accelerates, rolls at constant speed and
// stops; the follower rides its path 4 frames behind; the camera stands still.
scene "pair" { number 5; start 1; end 24; fps 25; width 160 }
material grey { color (0.5, 0.5, 0.5) }
model ball {
  primitive b = sphere { scale 0.5 }
  display b made_of grey
}
cast leader = ball
cast follower = ball
track lane = polyline (0, 0) (12, 0)
path leader on lane {
  accelerate 4 frames for 2
  constant to 8
  decelerate 8 frames to end
}
path follower follows leader lag 4 frames
camera main { at (0, 3, -12); lens 45deg }
shots { main 1..24 }
