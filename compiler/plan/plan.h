// Motion planning: the checked program becomes the animation table. Tracks are
// evaluated, motion segments placed frame by frame (§3.3–§3.5), shared paths
// followed with their lag (§5.4.3), and the verifier's findings (§3.6) reported
// at the segment that caused them. Then every keyed parameter (§4.2,
// compiler/plan/keyframes.h) and the helpers (§5.3: wind, staggers, anticipation,
// squash, collision warnings; compiler/plan/effects_plan.h). A construct the planner does not
// handle yet is an error at its location, never silently dropped.
#pragma once

#include <optional>

#include "compiler/plan/provenance.h"
#include "compiler/sema/program.h"
#include "compiler/syntax/diagnostics.h"
#include "table/table.h"

namespace ctl {

// With `provenance`, also records where every value came from (for `ctl status`).
std::optional<table::Table> plan(const Program& program, Diagnostics& diags,
                                 Provenance* provenance = nullptr);

}  // namespace ctl
