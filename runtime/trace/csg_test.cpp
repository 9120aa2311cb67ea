#include "runtime/trace/csg.h"

#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "table/limits.h"

namespace ctl::runtime {
namespace {

// Spans from (in, out) pairs; boundary normals point outward along t (in: -1, out: +1)
// and leaves record which list they came from.
SpanList make(std::initializer_list<std::pair<double, double>> spans, int leaf) {
  SpanList out;
  for (auto [a, b] : spans)
    out.push_back(Span{Boundary{a, Vec3(-1, 0, 0), leaf}, Boundary{b, Vec3(1, 0, 0), leaf}});
  return out;
}

std::vector<std::pair<double, double>> ts(const SpanList& s) {
  std::vector<std::pair<double, double>> out;
  for (const Span& span : s) out.emplace_back(span.in.t, span.out.t);
  return out;
}

using Pairs = std::vector<std::pair<double, double>>;

TEST(Csg, UnionMergesOverlapsAndKeepsGaps) {
  SpanList out;
  unite(make({{0, 2}, {5, 6}}, 0), make({{1, 3}, {4, 4.5}, {7, 8}}, 1), out);
  EXPECT_EQ(ts(out), (Pairs{{0, 3}, {4, 4.5}, {5, 6}, {7, 8}}));
  EXPECT_EQ(out[0].in.leaf, 0);
  EXPECT_EQ(out[0].out.leaf, 1);
  // Touching spans become one: the shared face is inside the union.
  unite(make({{0, 1}}, 0), make({{1, 2}}, 1), out);
  EXPECT_EQ(ts(out), (Pairs{{0, 2}}));
  // One span containing another.
  unite(make({{0, 10}}, 0), make({{2, 3}, {4, 5}}, 1), out);
  EXPECT_EQ(ts(out), (Pairs{{0, 10}}));
}

TEST(Csg, IntersectionKeepsOnlyTheOverlap) {
  SpanList out;
  intersect(make({{0, 2}, {5, 9}}, 0), make({{1, 6}, {8, 10}}, 1), out);
  EXPECT_EQ(ts(out), (Pairs{{1, 2}, {5, 6}, {8, 9}}));
  EXPECT_EQ(out[0].in.leaf, 1);
  EXPECT_EQ(out[0].out.leaf, 0);
  // Spans that only touch leave nothing (no zero-length slivers).
  intersect(make({{0, 1}}, 0), make({{1, 2}}, 1), out);
  EXPECT_TRUE(out.empty());
}

TEST(Csg, DifferenceCutsHolesAndFlipsTheCutterNormals) {
  SpanList out;
  subtract(make({{0, 10}}, 0), make({{2, 3}, {5, 6}}, 1), out);
  EXPECT_EQ(ts(out), (Pairs{{0, 2}, {3, 5}, {6, 10}}));
  // The hole's walls are the cutter's surfaces facing the other way.
  EXPECT_EQ(out[0].out.leaf, 1);
  EXPECT_EQ(out[0].out.normal, Vec3(1, 0, 0));  // cutter's entry normal was -x
  EXPECT_EQ(out[1].in.normal, Vec3(-1, 0, 0));
  // Between the cutters: from one's exit to the next one's entry, both flipped.
  EXPECT_EQ(out[1].in.leaf, 1);
  EXPECT_EQ(out[1].out.normal, Vec3(1, 0, 0));
  EXPECT_EQ(out[1].out.leaf, 1);
  EXPECT_EQ(out[2].in.normal, Vec3(-1, 0, 0));  // the last cutter's exit, flipped
  EXPECT_EQ(out[2].out.normal, Vec3(1, 0, 0));  // the span's own exit, as it was
  EXPECT_EQ(out[2].out.leaf, 0);
  // A cutter covering the start, the end, or the whole span.
  subtract(make({{0, 4}}, 0), make({{-1, 1}}, 1), out);
  EXPECT_EQ(ts(out), (Pairs{{1, 4}}));
  subtract(make({{0, 4}}, 0), make({{3, 5}}, 1), out);
  EXPECT_EQ(ts(out), (Pairs{{0, 3}}));
  subtract(make({{0, 4}, {6, 7}}, 0), make({{-1, 5}}, 1), out);
  EXPECT_EQ(ts(out), (Pairs{{6, 7}}));
  // One cutter spanning two spans.
  subtract(make({{0, 2}, {3, 5}}, 0), make({{1, 4}}, 1), out);
  EXPECT_EQ(ts(out), (Pairs{{0, 1}, {4, 5}}));
  // Coincident faces leave no sliver.
  subtract(make({{0, 2}}, 0), make({{1, 2 + 1e-12}}, 1), out);
  EXPECT_EQ(ts(out), (Pairs{{0, 1}}));
}

// Leaves backed by fixed span lists, counting how often each is asked.
class FixedLeaves : public LeafSpans {
 public:
  std::vector<SpanList> lists;
  mutable std::vector<int> asked;
  void spans(int primitive, double, double, SpanList& out) const override {
    ++asked[static_cast<std::size_t>(primitive)];
    for (const Span& s : lists[static_cast<std::size_t>(primitive)]) out.push_back(s);
  }
};

TEST(Csg, NestedTreeEvaluatesBottomUp) {
  // Appendix A's shape: head2 * (head - head5) - head3 - head4, along one line.
  FixedLeaves leaves;
  leaves.lists = {make({{0, 10}}, 0),     // head
                  make({{1, 9}}, 1),      // head5
                  make({{-5, 20}}, 2),    // head2
                  make({{-1, 0.5}}, 3),   // head3
                  make({{9.5, 12}}, 4)};  // head4
  leaves.asked.assign(5, 0);
  CsgTree tree;
  const int shell = csgCombine(tree, CsgOp::Difference, csgLeaf(tree, 0), csgLeaf(tree, 1));
  const int clipped = csgCombine(tree, CsgOp::Intersection, csgLeaf(tree, 2), shell);
  const int cut3 = csgCombine(tree, CsgOp::Difference, clipped, csgLeaf(tree, 3));
  csgCombine(tree, CsgOp::Difference, cut3, csgLeaf(tree, 4));
  std::string why;
  ASSERT_TRUE(validCsgTree(tree, 5, &why)) << why;
  SpanList out;
  evaluateCsg(tree, leaves, -100, 100, out);
  EXPECT_EQ(ts(out), (Pairs{{0.5, 1}, {9, 9.5}}));
  const Boundary* first = firstCrossing(out, 0.7, 100);
  ASSERT_NE(first, nullptr);
  EXPECT_EQ(first->t, 1);
  EXPECT_EQ(first->leaf, 1);
  EXPECT_EQ(first->normal, Vec3(1, 0, 0));  // head5's entry, flipped: the shell's inside wall
}

TEST(Csg, EmptyLeftSideSkipsTheRightSide) {
  FixedLeaves leaves;
  leaves.lists = {make({}, 0), make({{0, 1}}, 1)};
  leaves.asked.assign(2, 0);
  for (CsgOp op : {CsgOp::Intersection, CsgOp::Difference}) {
    CsgTree tree;
    csgCombine(tree, op, csgLeaf(tree, 0), csgLeaf(tree, 1));
    SpanList out;
    evaluateCsg(tree, leaves, -10, 10, out);
    EXPECT_TRUE(out.empty());
  }
  EXPECT_EQ(leaves.asked[0], 2);
  EXPECT_EQ(leaves.asked[1], 0);
}

TEST(Csg, WindowDropsSpansOutsideButKeepsStraddlingOnesWhole) {
  FixedLeaves leaves;
  leaves.lists = {make({{-3, -1}, {-0.5, 2}, {4, 5}}, 0)};
  leaves.asked.assign(1, 0);
  CsgTree tree;
  csgLeaf(tree, 0);
  SpanList out;
  evaluateCsg(tree, leaves, 0, 3, out);
  EXPECT_EQ(ts(out), (Pairs{{-0.5, 2}}));
  // The kept span moved to the front whole: its normals and leaf with it.
  EXPECT_EQ(out[0].in.normal, Vec3(-1, 0, 0));
  EXPECT_EQ(out[0].out.normal, Vec3(1, 0, 0));
  EXPECT_EQ(out[0].out.leaf, 0);
  // The ray starts inside: its first crossing is the way out.
  const Boundary* first = firstCrossing(out, 0, 3);
  ASSERT_NE(first, nullptr);
  EXPECT_EQ(first->t, 2);
  EXPECT_EQ(firstCrossing(out, 2, 3), nullptr);
}

TEST(Csg, UnionOfRealShapes) {
  // Two unit spheres 1.5 apart along x, seen end on: one span from -1 to 2.5.
  class Spheres : public LeafSpans {
   public:
    void spans(int primitive, double, double, SpanList& out) const override {
      const Ray local{Vec3(-5 - 1.5 * primitive, 0, 0), Vec3(1, 0, 0)};
      intersectUnit(Shape::Sphere, 0, local, primitive, out);
    }
  } spheres;
  CsgTree tree;
  csgCombine(tree, CsgOp::Union, csgLeaf(tree, 0), csgLeaf(tree, 1));
  SpanList out;
  evaluateCsg(tree, spheres, 0, 100, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_DOUBLE_EQ(out[0].in.t, 4);
  EXPECT_DOUBLE_EQ(out[0].out.t, 7.5);
  CsgTree both;
  csgCombine(both, CsgOp::Intersection, csgLeaf(both, 0), csgLeaf(both, 1));
  evaluateCsg(both, spheres, 0, 100, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_DOUBLE_EQ(out[0].in.t, 5.5);
  EXPECT_DOUBLE_EQ(out[0].out.t, 6);
}

TEST(Csg, ValidationCatchesBadIndicesAndCycles) {
  CsgTree tree;
  csgLeaf(tree, 3);
  std::string why;
  EXPECT_FALSE(validCsgTree(tree, 2, &why));
  EXPECT_NE(why.find("primitive 3"), std::string::npos);
  CsgTree cycle;
  cycle.nodes = {CsgNode{CsgOp::Union, -1, 0, 0}};
  cycle.root = 0;
  EXPECT_FALSE(validCsgTree(cycle, 1, &why));
  EXPECT_FALSE(validCsgTree(CsgTree{}, 1, &why));
}

// A union of `leaves` copies of primitive 0, as a left-leaning chain: `a + a + a …` parsed
// left to right is a tree as deep as it is wide.
CsgTree unionChain(int leaves) {
  CsgTree tree;
  int node = csgLeaf(tree, 0);
  for (int i = 1; i < leaves; ++i) node = csgCombine(tree, CsgOp::Union, node, csgLeaf(tree, 0));
  return tree;
}

// Regression: validation, evaluation and bounds recursed once per level, and a chain a few
// thousand levels deep (each level holding span lists of ~2 KB) overflowed the stack.
TEST(Csg, DeepTreesAreWalkedWithoutRecursion) {
  const CsgTree deep = unionChain(200'000);
  std::string why;
  EXPECT_FALSE(validCsgTree(deep, 1, &why));
  EXPECT_NE(why.find("more than 4096 leaves"), std::string::npos) << why;
  FixedLeaves leaves;
  leaves.lists = {make({{1, 2}}, 0)};
  leaves.asked.assign(1, 0);
  SpanList out;
  evaluateCsg(deep, leaves, 0, 10, out);
  EXPECT_EQ(ts(out), (Pairs{{1, 2}}));
  EXPECT_EQ(leaves.asked[0], 200'000);
  bool empty = true;
  const Aabb b = csgBounds(deep, {{Vec3(0), Vec3(1)}}, empty);
  EXPECT_FALSE(empty);
  EXPECT_EQ(b.hi, Vec3(1));
  // The same depth on the right: a - (a - (a - …)).
  CsgTree right;
  int node = csgLeaf(right, 0);
  for (int i = 1; i < 199'999; ++i)
    node = csgCombine(right, CsgOp::Difference, csgLeaf(right, 0), node);
  evaluateCsg(right, leaves, 0, 10, out);
  EXPECT_EQ(ts(out), (Pairs{{1, 2}}));  // an odd number of leaves: a - (a - a) = a
  csgBounds(right, {{Vec3(0), Vec3(1)}}, empty);
  EXPECT_FALSE(empty);
}

TEST(Csg, AnArenaReusedRayAfterRayGivesWhatAFreshEvaluationGives) {
  // Appendix A's head, then a union of spilling lists (more than the inline 8 spans),
  // then the head again, all through one arena: no stale span survives a reuse.
  FixedLeaves leaves;
  leaves.lists = {make({{0, 10}}, 0), make({{1, 9}}, 1), make({{-5, 20}}, 2), make({{-1, 0.5}}, 3),
                  make({{9.5, 12}}, 4)};
  leaves.asked.assign(5, 0);
  CsgTree head;
  const int shell = csgCombine(head, CsgOp::Difference, csgLeaf(head, 0), csgLeaf(head, 1));
  const int clipped = csgCombine(head, CsgOp::Intersection, csgLeaf(head, 2), shell);
  const int cut3 = csgCombine(head, CsgOp::Difference, clipped, csgLeaf(head, 3));
  csgCombine(head, CsgOp::Difference, cut3, csgLeaf(head, 4));
  FixedLeaves many;
  SpanList odd, even;
  for (int k = 0; k < 12; ++k) {
    odd.push_back(
        Span{Boundary{2.0 * k, Vec3(-1, 0, 0), 0}, Boundary{2.0 * k + 0.5, Vec3(1, 0, 0), 0}});
    even.push_back(
        Span{Boundary{2.0 * k + 1, Vec3(-1, 0, 0), 1}, Boundary{2.0 * k + 1.5, Vec3(1, 0, 0), 1}});
  }
  many.lists = {odd, even};
  many.asked.assign(2, 0);
  CsgTree both;
  csgCombine(both, CsgOp::Union, csgLeaf(both, 0), csgLeaf(both, 1));
  CsgArena arena;
  for (int round = 0; round < 3; ++round) {
    EXPECT_EQ(ts(evaluateCsg(head, leaves, -100, 100, arena)), (Pairs{{0.5, 1}, {9, 9.5}}));
    const SpanList& u = evaluateCsg(both, many, -100, 100, arena);
    ASSERT_EQ(u.size(), 24u);
    for (std::size_t k = 0; k < u.size(); ++k) EXPECT_EQ(u[k].in.t, 1.0 * static_cast<double>(k));
    // A window keeps only what overlaps it (spans straddling its ends whole).
    EXPECT_EQ(ts(evaluateCsg(both, many, 3.2, 5.2, arena)), (Pairs{{3, 3.5}, {4, 4.5}, {5, 5.5}}));
  }
  // The pool holds a few lists, however many rays used it.
  EXPECT_LE(arena.pool.size(), 4u);
}

TEST(Csg, SpanListsShrinkBackFromTheHeapKeepingTheirSpans) {
  SpanList s = make(
      {{0, 1}, {2, 3}, {4, 5}, {6, 7}, {8, 9}, {10, 11}, {12, 13}, {14, 15}, {16, 17}, {18, 19}},
      0);
  ASSERT_EQ(s.size(), 10u);
  s[1].in.t = 2.5;  // changed while on the heap
  s.truncate(3);
  EXPECT_EQ(ts(s), (Pairs{{0, 1}, {2.5, 3}, {4, 5}}));
  s.pop_back();
  EXPECT_EQ(ts(s), (Pairs{{0, 1}, {2.5, 3}}));
}

TEST(Csg, UnionOperandsAreTheTopLevelPartsLeftToRight) {
  // a + ((b * c) + d): parts a, b * c and d.
  CsgTree t;
  const int a = csgLeaf(t, 0);
  const int bc = csgCombine(t, CsgOp::Intersection, csgLeaf(t, 1), csgLeaf(t, 2));
  const int rest = csgCombine(t, CsgOp::Union, bc, csgLeaf(t, 3));
  csgCombine(t, CsgOp::Union, a, rest);
  const std::vector<int> parts = unionOperands(t);
  ASSERT_EQ(parts.size(), 3u);
  EXPECT_EQ(parts[0], a);
  EXPECT_EQ(parts[1], bc);
  EXPECT_EQ(t.nodes[static_cast<std::size_t>(parts[2])].primitive, 3);
  // A part as a tree of its own evaluates like the subtree it was.
  const CsgTree part = subtree(t, bc);
  EXPECT_EQ(part.nodes.size(), 3u);
  std::string why;
  EXPECT_TRUE(validCsgTree(part, 4, &why)) << why;
  FixedLeaves leaves;
  leaves.lists = {make({{0, 1}}, 0), make({{2, 6}}, 1), make({{4, 8}}, 2), make({{9, 10}}, 3)};
  leaves.asked.assign(4, 0);
  SpanList out;
  evaluateCsg(part, leaves, -100, 100, out);
  EXPECT_EQ(ts(out), (Pairs{{4, 6}}));
  evaluateCsg(t, leaves, -100, 100, out);
  EXPECT_EQ(ts(out), (Pairs{{0, 1}, {4, 6}, {9, 10}}));
  // No union at the root: the whole tree is the one part.
  EXPECT_EQ(unionOperands(part), (std::vector<int>{part.root}));
}

TEST(Csg, LeavesAtTheLimitAreValidAndPastItAreNot) {
  std::string why;
  EXPECT_TRUE(validCsgTree(unionChain(table::kMaxCsgLeaves), 1, &why)) << why;
  EXPECT_FALSE(validCsgTree(unionChain(table::kMaxCsgLeaves + 1), 1, &why));
  EXPECT_NE(why.find("more than 4096 leaves (the limit of one display)"), std::string::npos) << why;
}

TEST(Csg, ValidationRefusesASharedNode) {
  // Node 0 is both operands of node 1: a graph, not a tree; nested, such sharing doubles
  // the work per level.
  CsgTree shared;
  shared.nodes = {CsgNode{CsgOp::Leaf, 0, -1, -1}, CsgNode{CsgOp::Union, -1, 0, 0}};
  shared.root = 1;
  std::string why;
  EXPECT_FALSE(validCsgTree(shared, 1, &why));
  EXPECT_NE(why.find("two parents"), std::string::npos) << why;
}

TEST(Csg, BoundsFollowTheOperators) {
  const std::vector<Aabb> boxes = {{Vec3(0), Vec3(2)}, {Vec3(1), Vec3(3)}, {Vec3(5), Vec3(6)}};
  bool empty = true;
  CsgTree u;
  csgCombine(u, CsgOp::Union, csgLeaf(u, 0), csgLeaf(u, 1));
  Aabb b = csgBounds(u, boxes, empty);
  EXPECT_FALSE(empty);
  EXPECT_EQ(b.lo, Vec3(0));
  EXPECT_EQ(b.hi, Vec3(3));
  CsgTree i;
  csgCombine(i, CsgOp::Intersection, csgLeaf(i, 0), csgLeaf(i, 1));
  b = csgBounds(i, boxes, empty);
  EXPECT_EQ(b.lo, Vec3(1));
  EXPECT_EQ(b.hi, Vec3(2));
  CsgTree d;
  csgCombine(d, CsgOp::Difference, csgLeaf(d, 0), csgLeaf(d, 1));
  b = csgBounds(d, boxes, empty);
  EXPECT_EQ(b.hi, Vec3(2));
  CsgTree none;
  csgCombine(none, CsgOp::Intersection, csgLeaf(none, 0), csgLeaf(none, 2));
  csgBounds(none, boxes, empty);
  EXPECT_TRUE(empty);
}

}  // namespace
}  // namespace ctl::runtime
