// The table's models section (docs/table-format.md): what the runtime needs besides the
// rows to render a frame — the materials and models in use, the set's static part, the
// lights' and cast members' fixed properties and the render settings — taken from the
// checked program, so that the runtime reads only the table (SPEC §2).
#pragma once

#include <vector>

#include "compiler/sema/program.h"
#include "table/table.h"

namespace ctl {

// `objects` are the table's objects in code order (objects[i] has code i + 1): the
// script's, then the set's lights when the script has none.
table::Models exportModels(const Program& program, const std::vector<const decl::Object*>& objects);

}  // namespace ctl
