// A constructive solid geometry tree (a display's shape), stored flat: nodes refer to
// each other by index, leaves to their model's primitives by index. The compiler builds
// it, the table writes it in prefix form (`- * a b c` is (a * b) - c) and the runtime
// evaluates it as it is. Build with csgLeaf and csgCombine, operands first.
#pragma once

#include <optional>
#include <string_view>
#include <vector>

#include "table/names.h"

namespace ctl::table {

enum class CsgOp { Leaf, Union, Intersection, Difference };

// The operators' symbols, in the script, Appendix A files and the table alike.
inline constexpr NameList<CsgOp, 3> kCsgSymbols{{
    {CsgOp::Union, "+"},
    {CsgOp::Intersection, "*"},
    {CsgOp::Difference, "-"},
}};

constexpr std::string_view csgSymbol(CsgOp op) {
  return nameIn(kCsgSymbols, op);
}
constexpr std::optional<CsgOp> csgOpNamed(std::string_view w) {
  return valueIn(kCsgSymbols, w);
}

struct CsgNode {
  CsgOp op = CsgOp::Leaf;
  int primitive = -1;  // Leaf: index into the model's primitives
  int left = -1;       // operators: indices into CsgTree::nodes; Difference is left - right
  int right = -1;
  bool operator==(const CsgNode&) const = default;
};

struct CsgTree {
  std::vector<CsgNode> nodes;
  int root = -1;  // -1: empty
  bool operator==(const CsgTree&) const = default;
};

// Appends a node and makes it the root; returns its index.
inline int csgLeaf(CsgTree& tree, int primitive) {
  tree.nodes.push_back(CsgNode{CsgOp::Leaf, primitive, -1, -1});
  return tree.root = int(tree.nodes.size()) - 1;
}
inline int csgCombine(CsgTree& tree, CsgOp op, int left, int right) {
  tree.nodes.push_back(CsgNode{op, -1, left, right});
  return tree.root = int(tree.nodes.size()) - 1;
}

}  // namespace ctl::table
