cast chief = robot {
  mass 40
  arm left {
    joint shoulder { limit -90..90 }
    joint elbow { limit 0..150 }
  }
}

path chief on floor {
  accelerate 12 frames to 4.0
  turn 90% over 1..2
}
