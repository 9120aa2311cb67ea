// Motion planning: the checked program becomes the animation table. Tracks are
// evaluated, motion segments placed frame by frame (§3.3–§3.5), shared paths
// followed with their lag (§5.4.3), and the verifier's findings (§3.6) reported
// at the segment that caused them. A construct the planner does not handle yet
// is an error at its location, never silently dropped.
#pragma once

#include <optional>

#include "compiler/diagnostics.h"
#include "compiler/program.h"
#include "table/table.h"

namespace ctl {

std::optional<table::Table> plan(const Program& program, Diagnostics& diags);

}  // namespace ctl
