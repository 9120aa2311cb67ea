// A track declaration (decl::TrackDef, what the script wrote) evaluated into a Track
// (track.h): the one place the two meet, shared by the planner and the plan view.
#pragma once

#include "compiler/motion/track.h"
#include "compiler/sema/program.h"

namespace ctl {

Outcome<Track> evaluateTrack(const decl::TrackDef& def);

}  // namespace ctl
