// Cross-references, once every declaration is in: every name used refers to a
// thing of the right kind, frame ranges lie inside the scene, shots tile it.
#pragma once

#include "compiler/sema/program.h"
#include "compiler/syntax/diagnostics.h"

namespace ctl {

void resolve(Program& program, Diagnostics& diags);

}  // namespace ctl
