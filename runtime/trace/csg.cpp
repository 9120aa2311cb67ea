#include "runtime/trace/csg.h"

#include <fmt/format.h>

#include <algorithm>
#include <utility>

#include "table/limits.h"

namespace ctl::runtime {
namespace {

// `from` written into `to`, its normal negated when `flip` (a subtracted solid's
// crossings face the other way), field by field from where it lies.
void put(Boundary& to, const Boundary& from, bool flip) {
  to.t = from.t;
  to.normal = flip ? -from.normal : from.normal;
  to.leaf = from.leaf;
}

// Appends the span [in, ex] when it is longer than kSpanEpsilon, written in place from
// the operands' lists: a flipped Boundary, then a Span, built on the stack and copied
// with wide loads stalled on store forwarding at each step (most of subtract's time in
// alien 81; perf, issue 11).
void keep(SpanList& out, const Boundary& in, bool flipIn, const Boundary& ex, bool flipEx) {
  if (!(ex.t - in.t > kSpanEpsilon)) return;
  Span& s = out.append();
  put(s.in, in, flipIn);
  put(s.out, ex, flipEx);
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
    keep(out, in, false, ex, false);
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
    const Boundary* in = &s.in;  // where the piece to emit starts: s's entry, or the
    bool inFlipped = false;      // exit of a piece of b, flipped
    bool open = true;            // some of s after `in` is still to be emitted
    for (std::size_t k = j; k < b.size() && b[k].in.t < s.out.t; ++k) {
      if (b[k].in.t > in->t) keep(out, *in, inFlipped, b[k].in, true);
      if (b[k].out.t >= s.out.t) {
        open = false;
        break;
      }
      if (b[k].out.t > in->t) {
        in = &b[k].out;
        inFlipped = true;
      }
    }
    if (open) keep(out, *in, inFlipped, s.out, false);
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

// Pushes a visit by writing its fields in place: building a Visit on the stack and
// copying it made the copy's 16-byte load span two smaller stores, a store-forwarding
// stall on every node visited (perf, issue 11).
void visit(std::vector<CsgArena::Visit>& todo, int node, double lo, double hi) {
  CsgArena::Visit& v = todo.emplace_back();
  v.node = node;
  v.stage = 0;
  v.lo = lo;
  v.hi = hi;
}

}  // namespace

const SpanList& evaluateCsg(const CsgTree& tree, const LeafSpans& leaves, double lo, double hi,
                            CsgArena& arena) {
  // Every list of the last evaluation goes back to the pool.
  for (int d : arena.done) arena.give(d);
  arena.done.clear();
  arena.todo.clear();
  if (tree.root < 0 || !(lo < hi)) {
    arena.done.push_back(arena.take());
    return arena.at(arena.done.back());
  }
  visit(arena.todo, tree.root, lo, hi);
  while (!arena.todo.empty()) {
    CsgArena::Visit& v = arena.todo.back();
    const CsgNode& node = tree.nodes[static_cast<std::size_t>(v.node)];
    if (node.op == CsgOp::Leaf) {
      const int slot = arena.take();
      SpanList& r = arena.at(slot);
      leaves.spans(node.primitive, v.lo, v.hi, r);
      // Only the spans overlapping the window, and no slivers: compacted in place.
      std::size_t kept = 0;
      for (std::size_t k = 0; k < r.size(); ++k) {
        const Span& s = r[k];
        if (!(s.out.t > v.lo && s.in.t < v.hi && s.out.t - s.in.t > kSpanEpsilon)) continue;
        // Only a span that moves is copied: the shape has just written it, and copying
        // it onto itself stalled on store forwarding (perf, issue 11).
        if (kept != k) r[kept] = s;
        ++kept;
      }
      r.truncate(kept);
      arena.done.push_back(slot);
      arena.todo.pop_back();
      continue;
    }
    if (v.stage == 0) {
      v.stage = 1;
      const double l = v.lo, h = v.hi;  // v is not used after this: the push may move it
      visit(arena.todo, node.left, l, h);
      continue;
    }
    if (v.stage == 1) {
      v.stage = 2;
      if (node.op == CsgOp::Union) {
        const double l = v.lo, h = v.hi;
        visit(arena.todo, node.right, l, h);
        continue;
      }
      const SpanList& a = arena.at(arena.done.back());
      // An empty left side of an intersection or difference is the answer: its right
      // side is skipped, and otherwise looked at only where the left side is.
      if (a.empty()) {
        arena.todo.pop_back();
        continue;
      }
      const double l = std::max(v.lo, a.front().in.t), h = std::min(v.hi, a.back().out.t);
      visit(arena.todo, node.right, l, h);
      continue;
    }
    int bi = arena.done.back();
    arena.done.pop_back();
    const int ai = arena.done.back();
    // The result goes to a fresh list that takes a's place on the stack: no copies.
    auto combine = [&](auto op) {
      const int ri = arena.take();
      op(arena.at(ai), arena.at(bi), arena.at(ri));
      arena.give(ai);
      arena.done.back() = ri;
    };
    switch (node.op) {
      case CsgOp::Union:
        if (arena.at(ai).empty()) {
          arena.done.back() = bi;  // b is the answer; a goes back to the pool
          bi = ai;
        } else if (!arena.at(bi).empty()) {
          combine(unite);
        }
        break;
      case CsgOp::Intersection:
        if (arena.at(bi).empty()) {
          arena.at(ai).clear();
        } else {
          combine(intersect);
        }
        break;
      case CsgOp::Difference:
        if (!arena.at(bi).empty()) combine(subtract);
        break;
      case CsgOp::Leaf:
        break;
    }
    arena.give(bi);
    arena.todo.pop_back();
  }
  return arena.at(arena.done.back());
}

void evaluateCsg(const CsgTree& tree, const LeafSpans& leaves, double lo, double hi,
                 SpanList& out) {
  CsgArena arena;
  out = evaluateCsg(tree, leaves, lo, hi, arena);
}

const Boundary* firstCrossing(const SpanList& spans, double lo, double hi) {
  for (const Span& s : spans) {
    if (s.in.t > lo) return s.in.t < hi ? &s.in : nullptr;
    if (s.out.t > lo) return s.out.t < hi ? &s.out : nullptr;
  }
  return nullptr;
}

std::vector<int> unionOperands(const CsgTree& tree) {
  std::vector<int> operands;
  if (tree.root < 0) return operands;
  std::vector<int> todo{tree.root};
  while (!todo.empty()) {
    const int index = todo.back();
    todo.pop_back();
    const CsgNode& node = tree.nodes[static_cast<std::size_t>(index)];
    if (node.op == CsgOp::Union) {
      todo.push_back(node.right);
      todo.push_back(node.left);
    } else {
      operands.push_back(index);
    }
  }
  return operands;
}

CsgTree subtree(const CsgTree& tree, int node) {
  CsgTree out;
  // Nodes are copied in visiting order; `link` says where a copy's parent points to it.
  struct Todo {
    int from;
    int parent;  // index in out.nodes, -1 for the root
    bool left;
  };
  std::vector<Todo> todo{{node, -1, true}};
  while (!todo.empty()) {
    const Todo t = todo.back();
    todo.pop_back();
    const int copy = static_cast<int>(out.nodes.size());
    out.nodes.push_back(tree.nodes[static_cast<std::size_t>(t.from)]);
    if (t.parent < 0)
      out.root = copy;
    else
      (t.left ? out.nodes[static_cast<std::size_t>(t.parent)].left
              : out.nodes[static_cast<std::size_t>(t.parent)].right) = copy;
    const CsgNode& n = tree.nodes[static_cast<std::size_t>(t.from)];
    if (n.op != CsgOp::Leaf) {
      todo.push_back({n.right, copy, false});
      todo.push_back({n.left, copy, true});
    }
  }
  return out;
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
