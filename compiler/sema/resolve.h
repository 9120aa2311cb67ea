// Cross-references, once every declaration is in: every name used refers to a
// thing of the right kind, frame ranges lie inside the scene, shots tile it; and every
// duration written in frames or seconds becomes frames, at the scene's frame rate.
#pragma once

#include "compiler/sema/program.h"
#include "compiler/sema/stdlib_index.h"
#include "compiler/syntax/diagnostics.h"

namespace ctl {

// `stdlib`, when given, adds to an unknown model, material or set the stdlib file
// that defines it.
void resolve(Program& program, Diagnostics& diags, StdlibIndex* stdlib = nullptr);

}  // namespace ctl
