// What `ctl catalogue` shows of a script (thesis §2.4.1, §2.4.2, Figs 2.2, 2.6): the set
// menu and the cast menu. Each set and each cast member a file defines becomes one entry:
// a one-frame animation table holding its models (compiler/scene_export), its lights and
// the row that places it, but no camera — the runtime frames the front elevation
// (runtime/output/catalogue.h). The stdlib's cast files define models, not cast members
// (stdlib/README.md), so a model the file defines that no set places and no cast member of
// the file wears is a cast entry too.
#pragma once

#include <string>
#include <vector>

#include "compiler/sema/program.h"
#include "table/table.h"

namespace ctl {

struct CatalogueEntry {
  enum class Kind { set, cast } kind = Kind::cast;
  std::string label;  // the set's or cast member's name; "NAME: POSE" for a later pose
  table::Table table;
};

struct CatalogueOptions {
  bool allPoses = false;  // every pose of a cast member's cycles, not only its first
};

// The entries defined in `file` (one of the program's source files; imports are not
// listed): sets first, then cast members and models, each in the order they are written.
std::vector<CatalogueEntry> catalogueEntries(const Program& program, const SourceFile* file,
                                             const CatalogueOptions& options = {});

}  // namespace ctl
