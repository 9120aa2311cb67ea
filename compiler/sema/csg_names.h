// A display's CSG expression with its names resolved: each leaf to the index of
// the model's primitive it names, each operator to the table's (table/csg.h). The
// forms only parse a `display`; this is the resolution, for a script's displays
// and (csgOpOf) an Appendix A file's DISPLAY lines.
#pragma once

#include "compiler/sema/program.h"
#include "compiler/syntax/ast.h"
#include "compiler/syntax/diagnostics.h"

namespace ctl {

// A CSG operator as the model keeps it.
table::CsgOp csgOpOf(ast::Csg::Op op);

// Adds `c` to `tree`, operands first, and returns its node. A name that is no
// primitive of `model` is an error at the name (with the closest one) and clears
// `ok`; `quiet`: the model's primitives had errors, so a name not found is most
// likely one of those and is not reported again. A shape more than table::kMaxCsgDepth
// operators deep is an error (`depth`: the operators above `c`).
int csgFromNames(const ast::Csg& c, const decl::Model& model, table::CsgTree& tree,
                 Diagnostics& diags, bool& ok, bool quiet, int depth = 0);

}  // namespace ctl
