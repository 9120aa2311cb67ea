#include "runtime/trace/csg.h"

#include <fmt/format.h>

#include <algorithm>
#include <utility>

#include "table/limits.h"

namespace ctl::runtime {
namespace {

Boundary flipped(Boundary b) {
  b.normal = -b.normal;
  return b;
}

void keep(SpanList& out, const Boundary& in, const Boundary& ex) {
  if (ex.t - in.t > kSpanEpsilon) out.push_back(Span{in, ex});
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

// Every walk over a tree is a loop over an explicit stack, never recursion: a table or a
// model file can describe a tree thousands of levels deep (a long union is a chain), and
// each level of a recursive walk held span lists of ~2 KB on a render thread's stack.

bool validCsgTree(const CsgTree& tree, int primitiveCount, std::string* why) {
  auto fail = [&](std::string message) {
    if (why) *why = std::move(message);
    return false;
  };
  if (tree.root < 0) return fail("the CSG tree has no root");
  // Each node is reached at most once from the root: a second visit is a cycle or a node
  // with two parents, both of which a tree written in prefix form cannot have.
  std::vector<char> seen(tree.nodes.size(), 0);
  std::vector<int> todo{tree.root};
  int leafCount = 0;
  while (!todo.empty()) {
    const int index = todo.back();
    todo.pop_back();
    if (index < 0 || index >= static_cast<int>(tree.nodes.size()))
      return fail(fmt::format("CSG node index {} is out of range", index));
    char& s = seen[static_cast<std::size_t>(index)];
    if (s) return fail(fmt::format("CSG node {} is its own ancestor or has two parents", index));
    s = 1;
    const CsgNode& node = tree.nodes[static_cast<std::size_t>(index)];
    if (node.op == CsgOp::Leaf) {
      if (node.primitive < 0 || node.primitive >= primitiveCount)
        return fail(fmt::format("CSG leaf {} names primitive {}, but the model has {}", index,
                                node.primitive, primitiveCount));
      if (++leafCount > table::kMaxCsgLeaves)
        return fail(fmt::format("the CSG tree has more than {} leaves (the limit of one display)",
                                table::kMaxCsgLeaves));
    } else {
      todo.push_back(node.right);
      todo.push_back(node.left);
    }
  }
  return true;
}

namespace {

// A node on the way down (stage 0), between its operands (1), or after both (2).
struct Visit {
  int node;
  int stage;
  double lo, hi;
};

}  // namespace

void evaluateCsg(const CsgTree& tree, const LeafSpans& leaves, double lo, double hi,
                 SpanList& out) {
  out.clear();
  if (tree.root < 0 || !(lo < hi)) return;
  std::vector<Visit> todo{Visit{tree.root, 0, lo, hi}};
  std::vector<SpanList> done;  // the spans of finished subtrees, left operand below right
  SpanList scratch;
  while (!todo.empty()) {
    Visit& v = todo.back();
    const CsgNode& node = tree.nodes[static_cast<std::size_t>(v.node)];
    if (node.op == CsgOp::Leaf) {
      scratch.clear();
      leaves.spans(node.primitive, v.lo, v.hi, scratch);
      SpanList& r = done.emplace_back();
      for (const Span& s : scratch)
        if (s.out.t > v.lo && s.in.t < v.hi && s.out.t - s.in.t > kSpanEpsilon) r.push_back(s);
      todo.pop_back();
      continue;
    }
    if (v.stage == 0) {
      v.stage = 1;
      todo.push_back(Visit{node.left, 0, v.lo, v.hi});
      continue;
    }
    if (v.stage == 1) {
      v.stage = 2;
      if (node.op == CsgOp::Union) {
        todo.push_back(Visit{node.right, 0, v.lo, v.hi});
        continue;
      }
      const SpanList& a = done.back();
      // An empty left side of an intersection or difference is the answer: its right
      // side is skipped, and otherwise looked at only where the left side is.
      if (a.empty()) {
        todo.pop_back();
        continue;
      }
      todo.push_back(
          Visit{node.right, 0, std::max(v.lo, a.front().in.t), std::min(v.hi, a.back().out.t)});
      continue;
    }
    SpanList b = std::move(done.back());
    done.pop_back();
    SpanList& a = done.back();
    switch (node.op) {
      case CsgOp::Union:
        if (a.empty()) {
          a = std::move(b);
        } else if (!b.empty()) {
          unite(a, b, scratch);
          a = scratch;
        }
        break;
      case CsgOp::Intersection:
        if (b.empty()) {
          a.clear();
        } else {
          intersect(a, b, scratch);
          a = scratch;
        }
        break;
      case CsgOp::Difference:
        if (!b.empty()) {
          subtract(a, b, scratch);
          a = scratch;
        }
        break;
      case CsgOp::Leaf:
        break;
    }
    todo.pop_back();
  }
  out = std::move(done.back());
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
  struct Bounds {
    Aabb box;
    bool empty;
  };
  std::vector<std::pair<int, bool>> todo{{tree.root, false}};  // node, operands done
  std::vector<Bounds> done;
  while (!todo.empty()) {
    auto [index, operandsDone] = todo.back();
    todo.pop_back();
    const CsgNode& node = tree.nodes[static_cast<std::size_t>(index)];
    if (node.op == CsgOp::Leaf) {
      done.push_back({primitiveBounds[static_cast<std::size_t>(node.primitive)], false});
      continue;
    }
    if (!operandsDone) {
      todo.push_back({index, true});
      todo.push_back({node.right, false});
      todo.push_back({node.left, false});
      continue;
    }
    const Bounds b = done.back();
    done.pop_back();
    Bounds& a = done.back();
    switch (node.op) {
      case CsgOp::Union:
        if (a.empty) {
          a = b;
        } else if (!b.empty) {
          a.box = {glm::min(a.box.lo, b.box.lo), glm::max(a.box.hi, b.box.hi)};
        }
        break;
      case CsgOp::Intersection: {
        const Aabb c{glm::max(a.box.lo, b.box.lo), glm::min(a.box.hi, b.box.hi)};
        a.empty = a.empty || b.empty || c.lo.x > c.hi.x || c.lo.y > c.hi.y || c.lo.z > c.hi.z;
        a.box = c;
        break;
      }
      case CsgOp::Difference:  // at most the left side
      case CsgOp::Leaf:
        break;
    }
  }
  empty = done.back().empty;
  return done.back().box;
}

}  // namespace ctl::runtime
