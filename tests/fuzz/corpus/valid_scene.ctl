scene intro {
  camera main = perspective { fov 45; position (0, 2, -10); look_at (0, 0, 0) }
  cast chief = robot { mass 40 }
  path chief on floor {
    accelerate 12 frames to 4.0
    wait 6
    decelerate 12 frames to 0
  }
  render 1..120 at 24:1 quality 90%
}
