// Constructive solid geometry on span lists: union, intersection and difference of
// what a ray is inside, evaluated bottom-up over a CsgTree (scene.h).
#pragma once

#include <string>
#include <vector>

#include "runtime/trace/scene.h"
#include "runtime/trace/shapes.h"
#include "runtime/trace/spans.h"

namespace ctl::runtime {

// Every span operation drops pieces no longer than this, and union joins spans whose
// gap is no longer than this, so coincident faces (a cube face on a sphere's cut)
// leave neither slivers nor cracks. It is in t, and the tracer's rays have unit world
// direction, so it is a world distance.
inline constexpr double kSpanEpsilon = 1e-9;

// Each writes into `out` (cleared first; it must not alias an input).
void unite(const SpanList& a, const SpanList& b, SpanList& out);
void intersect(const SpanList& a, const SpanList& b, SpanList& out);
void subtract(const SpanList& a, const SpanList& b, SpanList& out);  // a - b: b's
                                                                     // crossings flip

// Trees are built with table::csgLeaf and table::csgCombine (table/csg.h).

// True when every index is in range, the tree has a root, every node has at most one
// parent (so no node is its own ancestor) and it has at most table::kMaxCsgLeaves leaves;
// otherwise false with the reason in `why`.
bool validCsgTree(const CsgTree& tree, int primitiveCount, std::string* why = nullptr);

// Where the tree's leaves come from: spans of one primitive along the ray being
// traced. Only spans overlapping [lo, hi] matter; a source may skip a primitive whose
// bounds the ray misses there.
class LeafSpans {
 public:
  virtual ~LeafSpans() = default;
  virtual void spans(int primitive, double lo, double hi, SpanList& out) const = 0;
};

// evaluateCsg's working storage, kept from one ray to the next so that, once warm, a
// ray allocates nothing: one per thread (the tracer keeps one per render thread).
// Span lists live in a pool and the stack of finished subtrees holds pool indices, so
// combining two operands writes a third list and moves nothing.
class CsgArena {
 public:
  // A node on the way down (stage 0), between its operands (1), after (2). Aligned so
  // that no visit's window straddles a cache line: a 16-byte load of one that did missed
  // store forwarding, and whether any did depended on where the heap put `todo` (alien
  // 81 was 5% slower after an unrelated change to the tracer moved it; perf).
  struct alignas(32) Visit {
    int node;
    int stage;
    double lo, hi;
  };
  std::vector<Visit> todo;
  std::vector<int> done;  // pool indices of finished subtrees, left operand below right
  std::vector<int> free;  // pool indices not in use
  std::vector<SpanList> pool;

  // A cleared list from the pool, by index (the pool may grow: indices stay valid,
  // references do not).
  int take() {
    if (free.empty()) {
      pool.emplace_back();
      return static_cast<int>(pool.size()) - 1;
    }
    const int i = free.back();
    free.pop_back();
    pool[static_cast<std::size_t>(i)].clear();
    return i;
  }
  void give(int i) { free.push_back(i); }
  SpanList& at(int i) { return pool[static_cast<std::size_t>(i)]; }
};

// The spans of the whole tree that overlap [lo, hi] (spans straddling lo or hi are kept
// whole), in `arena`; the reference is valid until the arena's next evaluation. Early
// exits: an empty left side of an intersection or difference skips the right side, whose
// window narrows to the left side's extent; an empty right side of an intersection
// empties it without a merge.
const SpanList& evaluateCsg(const CsgTree& tree, const LeafSpans& leaves, double lo, double hi,
                            CsgArena& arena);
// The same with an arena of its own, copied to `out`.
void evaluateCsg(const CsgTree& tree, const LeafSpans& leaves, double lo, double hi, SpanList& out);

// The first crossing with lo < t < hi, or nullptr.
const Boundary* firstCrossing(const SpanList& spans, double lo, double hi);

// The operands of the tree's top-level unions, left to right, as node indices: for
// `a + (b + c*d)` the nodes of a, b and c*d; for a tree whose root is no union, the root.
std::vector<int> unionOperands(const CsgTree& tree);

// The subtree rooted at `node`, as a tree of its own (only its nodes, renumbered).
CsgTree subtree(const CsgTree& tree, int node);

// A box holding the tree's solid, from boxes of its primitives (indexed like
// Model::primitives); `empty` is set when the solid is certainly empty.
Aabb csgBounds(const CsgTree& tree, const std::vector<Aabb>& primitiveBounds, bool& empty);

}  // namespace ctl::runtime
