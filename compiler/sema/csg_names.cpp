#include "compiler/sema/csg_names.h"

#include <fmt/format.h>

#include "compiler/syntax/spelling.h"
#include "table/limits.h"

namespace ctl {

table::CsgOp csgOpOf(ast::Csg::Op op) {
  switch (op) {
    case ast::Csg::Op::Leaf:
      return table::CsgOp::Leaf;
    case ast::Csg::Op::Union:
      return table::CsgOp::Union;
    case ast::Csg::Op::Intersection:
      return table::CsgOp::Intersection;
    case ast::Csg::Op::Difference:
      return table::CsgOp::Difference;
  }
  return table::CsgOp::Leaf;
}

int csgFromNames(const ast::Csg& c, const decl::Model& m, table::CsgTree& tree, Diagnostics& diags,
                 bool& ok, bool quiet, int depth) {
  if (c.op == ast::Csg::Op::Leaf) {
    int primitive = -1;
    for (size_t i = 0; i < m.primitives.size(); ++i)
      if (m.primitives[i].name == c.name) primitive = int(i);
    if (primitive < 0 && quiet) {
      ok = false;
    } else if (primitive < 0) {
      std::vector<std::string> names;
      for (const auto& p : m.primitives) names.push_back(p.name);
      std::string hint = closestMatch(c.name, names);
      diags.error(c.range,
                  fmt::format("no primitive '{}' in model '{}'{}", c.name, m.name,
                              hint.empty() ? "" : fmt::format("; did you mean '{}'?", hint)),
                  DiagCode::UnknownName);
      ok = false;
    }
    return table::csgLeaf(tree, primitive);
  }
  if (!c.left || !c.right) {
    ok = false;
    return -1;
  }
  // The table's limit (table/limits.h): a reader refuses a deeper shape, so a script may not
  // make one. `a + b + c + …` is one operator deeper per term; grouping halves it.
  if (depth >= table::kMaxCsgDepth) {
    diags.error(c.range,
                fmt::format("the shape is more than {} operators deep (the limit); group "
                            "its terms, as in (a + b + c) + (d + e + f), or split the display",
                            table::kMaxCsgDepth),
                DiagCode::TooDeep);
    ok = false;
    return -1;
  }
  const int left = csgFromNames(*c.left, m, tree, diags, ok, quiet, depth + 1);
  const int right = csgFromNames(*c.right, m, tree, diags, ok, quiet, depth + 1);
  return table::csgCombine(tree, csgOpOf(c.op), left, right);
}

}  // namespace ctl
