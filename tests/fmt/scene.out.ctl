// A scene, written in a hurry.
scene demo { frames 240; rate 24 }

cast chief = robot { mass 40; height 1.80 }
cast dog = quadruped {
  mass 12.5 // kg
  colour "brown \"ish\""
}

model head { // the robot's head
  display head2 * (head - head5) - head3
  display (a + b) scale (1, 1, 2.0)
  display a - (b - c)
}
path chief on floor {
  accelerate 12 frames to 4.0
  turn 90deg
  wait 10%
  look -> dog
  range 0..1.5
  aspect 16:9

  // more later
}
// end of scene
