#include "runtime/trace/csg.h"

#include <fmt/format.h>

#include <algorithm>

namespace ctl::runtime {
namespace {

Boundary flipped(Boundary b) {
  b.normal = -b.normal;
  return b;
}

void keep(SpanList& out, const Boundary& in, const Boundary& ex) {
  if (ex.t - in.t > kSpanEpsilon) out.push_back(Span{in, ex});
}

void evaluateNode(const CsgTree& tree, int index, const LeafSpans& leaves, double lo, double hi,
                  SpanList& out) {
  out.clear();
  const CsgNode& node = tree.nodes[static_cast<std::size_t>(index)];
  if (node.op == CsgOp::Leaf) {
    SpanList all;
    leaves.spans(node.primitive, lo, hi, all);
    for (const Span& s : all)
      if (s.out.t > lo && s.in.t < hi && s.out.t - s.in.t > kSpanEpsilon) out.push_back(s);
    return;
  }
  SpanList a, b;
  evaluateNode(tree, node.left, leaves, lo, hi, a);
  switch (node.op) {
    case CsgOp::Union:
      evaluateNode(tree, node.right, leaves, lo, hi, b);
      if (a.empty()) {
        out = b;
      } else if (b.empty()) {
        out = a;
      } else {
        unite(a, b, out);
      }
      return;
    case CsgOp::Intersection:
    case CsgOp::Difference: {
      if (a.empty()) return;
      evaluateNode(tree, node.right, leaves, std::max(lo, a.front().in.t),
                   std::min(hi, a.back().out.t), b);
      if (node.op == CsgOp::Intersection) {
        if (!b.empty()) intersect(a, b, out);
      } else if (b.empty()) {
        out = a;
      } else {
        subtract(a, b, out);
      }
      return;
    }
    case CsgOp::Leaf:
      return;
  }
}

bool checkNode(const CsgTree& tree, int index, int primitiveCount, std::vector<char>& state,
               std::string* why) {
  auto fail = [&](std::string message) {
    if (why) *why = std::move(message);
    return false;
  };
  if (index < 0 || index >= static_cast<int>(tree.nodes.size()))
    return fail(fmt::format("CSG node index {} is out of range", index));
  auto& s = state[static_cast<std::size_t>(index)];
  if (s == 1) return fail(fmt::format("CSG node {} is its own ancestor", index));
  if (s == 2) return true;
  s = 1;
  const CsgNode& node = tree.nodes[static_cast<std::size_t>(index)];
  if (node.op == CsgOp::Leaf) {
    if (node.primitive < 0 || node.primitive >= primitiveCount)
      return fail(fmt::format("CSG leaf {} names primitive {}, but the model has {}", index,
                              node.primitive, primitiveCount));
  } else if (!checkNode(tree, node.left, primitiveCount, state, why) ||
             !checkNode(tree, node.right, primitiveCount, state, why)) {
    return false;
  }
  s = 2;
  return true;
}

Aabb boundsOf(const CsgTree& tree, int index, const std::vector<Aabb>& prims, bool& empty) {
  const CsgNode& node = tree.nodes[static_cast<std::size_t>(index)];
  if (node.op == CsgOp::Leaf) {
    empty = false;
    return prims[static_cast<std::size_t>(node.primitive)];
  }
  bool emptyA = false, emptyB = false;
  const Aabb a = boundsOf(tree, node.left, prims, emptyA);
  const Aabb b = boundsOf(tree, node.right, prims, emptyB);
  switch (node.op) {
    case CsgOp::Union:
      empty = emptyA && emptyB;
      if (emptyA) return b;
      if (emptyB) return a;
      return {glm::min(a.lo, b.lo), glm::max(a.hi, b.hi)};
    case CsgOp::Intersection: {
      const Aabb c{glm::max(a.lo, b.lo), glm::min(a.hi, b.hi)};
      empty = emptyA || emptyB || c.lo.x > c.hi.x || c.lo.y > c.hi.y || c.lo.z > c.hi.z;
      return c;
    }
    case CsgOp::Difference:
    case CsgOp::Leaf:
      break;
  }
  empty = emptyA;
  return a;
}

}  // namespace

void unite(const SpanList& a, const SpanList& b, SpanList& out) {
  out.clear();
  std::size_t i = 0, j = 0;
  while (i < a.size() || j < b.size()) {
    const bool takeA = j >= b.size() || (i < a.size() && a[i].in.t <= b[j].in.t);
    const Span& s = takeA ? a[i++] : b[j++];
    if (!out.empty() && s.in.t <= out.back().out.t + kSpanEpsilon) {
      if (s.out.t > out.back().out.t) out.back().out = s.out;
    } else {
      out.push_back(s);
    }
  }
}

void intersect(const SpanList& a, const SpanList& b, SpanList& out) {
  out.clear();
  std::size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    const Boundary& in = a[i].in.t >= b[j].in.t ? a[i].in : b[j].in;
    const Boundary& ex = a[i].out.t <= b[j].out.t ? a[i].out : b[j].out;
    keep(out, in, ex);
    if (a[i].out.t < b[j].out.t)
      ++i;
    else
      ++j;
  }
}

void subtract(const SpanList& a, const SpanList& b, SpanList& out) {
  out.clear();
  std::size_t j = 0;
  for (const Span& s : a) {
    while (j < b.size() && b[j].out.t <= s.in.t) ++j;
    Boundary in = s.in;
    bool open = true;  // some of s after `in` is still to be emitted
    for (std::size_t k = j; k < b.size() && b[k].in.t < s.out.t; ++k) {
      if (b[k].in.t > in.t) keep(out, in, flipped(b[k].in));
      if (b[k].out.t >= s.out.t) {
        open = false;
        break;
      }
      if (b[k].out.t > in.t) in = flipped(b[k].out);
    }
    if (open) keep(out, in, s.out);
  }
}

bool validCsgTree(const CsgTree& tree, int primitiveCount, std::string* why) {
  if (tree.root < 0) {
    if (why) *why = "the CSG tree has no root";
    return false;
  }
  std::vector<char> state(tree.nodes.size(), 0);
  return checkNode(tree, tree.root, primitiveCount, state, why);
}

void evaluateCsg(const CsgTree& tree, const LeafSpans& leaves, double lo, double hi,
                 SpanList& out) {
  out.clear();
  if (tree.root < 0 || !(lo < hi)) return;
  evaluateNode(tree, tree.root, leaves, lo, hi, out);
}

const Boundary* firstCrossing(const SpanList& spans, double lo, double hi) {
  for (const Span& s : spans) {
    if (s.in.t > lo) return s.in.t < hi ? &s.in : nullptr;
    if (s.out.t > lo) return s.out.t < hi ? &s.out : nullptr;
  }
  return nullptr;
}

Aabb csgBounds(const CsgTree& tree, const std::vector<Aabb>& primitiveBounds, bool& empty) {
  empty = true;
  if (tree.root < 0) return {};
  return boundsOf(tree, tree.root, primitiveBounds, empty);
}

}  // namespace ctl::runtime
