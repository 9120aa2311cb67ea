// A track declaration (decl::TrackDef, what the script wrote) evaluated into a Track
// (track.h): the one place the two meet, shared by the planner and the plan view.
#pragma once

#include "compiler/program.h"
#include "compiler/track.h"

namespace ctl {

Outcome<Track> evaluateTrack(const decl::TrackDef& def);

}  // namespace ctl
