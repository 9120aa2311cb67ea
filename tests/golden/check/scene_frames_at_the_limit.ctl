// docs/limits.md: a scene of 200000 frames, the limit (table::kMaxSceneFrames), checks clean.
// Checked only: planning it costs ~2 GB.
scene "t" { start 5; end 200004 }
