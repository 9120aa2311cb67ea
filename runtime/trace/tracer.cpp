#include "runtime/trace/tracer.h"

#include <embree3/rtcore.h>
#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <map>
#include <new>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "runtime/image/image_io.h"
#include "runtime/trace/camera.h"
#include "runtime/trace/csg.h"
#include "runtime/trace/frame_reuse.h"
#include "runtime/trace/sampling.h"
#include "runtime/trace/shapes.h"
#include "runtime/trace/trace_resources.h"

namespace ctl::runtime {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// One primitive of one instance, ready to meet world rays. What a ray query reads comes
// first, together: the shape, the map into unit space and the unit box.
struct PlacedPrimitive {
  Shape shape = Shape::Sphere;  // the table's primitive's
  bool degenerate = false;      // a zero or non-finite scale: it contains nothing
  // Whether the unit-box test pays before the shape's own: it does for the torus (a
  // quartic), the cylinder and the cone (quadrics after a slab). A sphere's quadratic or
  // a cube's slabs cost less than the box's six divisions and reject the same rays: the
  // box is padded, and spans outside [lo, hi] are dropped by every caller (issue 11).
  bool unitBoxFirst = true;
  double tube = 0.25;
  Mat4 unitFromWorld{1.0};
  Aabb unitBox;
  // The unit box carried to the world and padded: a cheap test before the ray is taken
  // into unit space (double-precision matrix products, the box test there rejected most
  // leaves: issue 11). Padded so that it never rejects what the unit-space test keeps.
  Aabb worldBox;
  glm::dmat3 normalToWorld{1.0};  // inverse transpose of world-from-unit
};

// One solid of one instance. Its tree is cut at its top-level unions into parts, each
// one Embree user primitive with its own box (see SolidPart).
struct PlacedSolid {
  int instance = 0;
  const CsgTree* tree = nullptr;
  Material material;
  int texture = -1;   // index into TracerState::textures
  std::string label;  // for messages: "instance 2, model 'robot', solid 0"
  int firstPart = 0;  // its parts: TracerState::parts[firstPart, firstPart + partCount)
  int partCount = 0;
};

// One operand of a solid's top-level unions (the whole tree when its root is no union):
// a single primitive, or an intersection or difference. A solid `a + b + c*d` has the
// parts a, b and c*d. A ray that starts outside every part of its solid first meets the
// solid where it first enters any part (the union's first span is the one that starts
// first), so each part is its own Embree primitive, found through its own tight box, and
// its spans are all that is built; only a ray starting inside a part (a refracted ray,
// a camera inside a wall) needs the union of them all.
struct SolidPart {
  // The part's primitive when the part is one (most parts: floors, walls, balls, eyes),
  // else null: its first span comes straight from the shape (primitiveFirstSpan).
  const PlacedPrimitive* primitive = nullptr;
  int leaf = -1;  // that primitive's index in its model
  int solid = 0;
  int order = 0;      // its place among its solid's parts, left to right: the union's
                      // tie-break (equal entries: the left operand's crossing is kept)
  int firstPart = 0;  // its solid's parts (PlacedSolid's), kept here for the callbacks
  int partCount = 0;
  CsgTree tree;  // the part's subtree (the solid's nodes, rooted at the part)
  Aabb worldBounds;
};

// The parts one Embree geometry holds: its primitive i is TracerState::parts[parts[i]].
struct PartSet {
  const TracerState* state = nullptr;
  std::vector<int> parts;
  unsigned geomID = RTC_INVALID_GEOMETRY_ID;
};

struct Hit {
  double t = kInf;
  int solid = -1;
  int order = 0;  // which of its solid's parts (SolidPart::order) the crossing is on
  Boundary boundary;
  int part = -1;  // the part (TracerState::parts) whose own first entry it is; -1 when
                  // the solid's whole tree gave it (the ray started inside the solid)
};

// Where a ray is in or out of a translucent solid.
struct Medium {
  bool inside = false;
  double attenRate = 0.0;
};

}  // namespace

struct TracerState {
  std::uint64_t id = 0;  // unique to this tracer: keys the per-thread shadow cache
  Scene scene;
  std::vector<std::vector<PlacedPrimitive>> instances;  // per instance, per model primitive
  std::vector<PlacedSolid> solids;
  std::vector<SolidPart> parts;
  std::vector<std::shared_ptr<const Image>> textures;  // the job's (TraceResources)
  bool anyTranslucent = false;
  std::unique_ptr<TraceResources> ownResources;  // a tracer made without a job's
  TraceResources* resources = nullptr;
  // evaluateCsg's storage, one per render thread, reused ray after ray.
  mutable tbb::enumerable_thread_specific<CsgArena> arenas;
  // Every solid, for closest hits; the opaque ones alone, for shadow rays that stop at
  // the first thing they meet; the translucent ones alone, for the shadow rays' walk
  // through what lets light through (null when there are none).
  RTCScene rtcScene = nullptr;
  RTCScene opaqueScene = nullptr;
  RTCScene translucentScene = nullptr;
  Aabb translucentBox{Vec3(kInf), Vec3(-kInf)};  // around every translucent part
  Watch watch;  // frame reuse: the boxes whose meeting lowers a sample's validity
  Aabb watchBox{Vec3(kInf), Vec3(-kInf)};  // around them all: most segments miss it
  // The watched boxes in runs of kWatchGroup, each with the box around it, so that a
  // segment inside watchBox tests a few boxes, not all of the frames ahead.
  struct WatchGroup {
    Aabb box{Vec3(kInf), Vec3(-kInf)};
    std::size_t begin = 0, end = 0;
  };
  static constexpr std::size_t kWatchGroup = 8;
  std::vector<WatchGroup> watchGroups;
  PartSet allParts, opaqueParts, translucentParts;
  // The opaque parts that are one plane, kept out of opaqueScene: a plane's box holds
  // nearly every ray, so Embree called each shadow ray's plane back; they are asked
  // directly instead, the same test (occluded).
  std::vector<int> opaquePlanes;
};

namespace {

// Whether origin + t·direction meets the box for some lo <= t <= hi (a slab test;
// `inverse` is 1 / direction per axis, ±inf along a zero component).
[[gnu::always_inline]] inline bool segmentMeetsBox(const Ray& r, const Vec3& inverse,
                                                   const Aabb& box, double lo, double hi) {
  for (int a = 0; a < 3; ++a) {
    const double o = r.origin[a];
    if (r.direction[a] == 0.0) {
      if (o < box.lo[a] || o > box.hi[a]) return false;
      continue;
    }
    double t1 = (box.lo[a] - o) * inverse[a], t2 = (box.hi[a] - o) * inverse[a];
    if (t1 > t2) std::swap(t1, t2);
    lo = std::max(lo, t1);
    hi = std::min(hi, t2);
    if (lo > hi) return false;
  }
  return true;
}

// What the callbacks are handed, first in either context: Embree's own part, and whether
// the query is one ray (a QueryContext) or a packet of them (a PacketContext).
struct ContextHead {
  RTCIntersectContext base;
  bool packet = false;
};

// An Embree query extended with what the callbacks need: the ray in double precision
// and the best crossing so far (Embree passes the context to the callbacks unchanged).
// The ray is the caller's, not a copy: copying a Ray just built from pieces read it
// back with 16-byte loads over smaller stores, a store-forwarding stall that was 10% of
// shade's own time (perf, issue 11). It outlives the query.
struct QueryContext {
  // `inv`: 1 / r.direction, from the caller (a shadow ray's queries share it).
  QueryContext(const TracerState& st, const Ray& r, const Vec3& inv, double lo, double hi)
      : state(&st), ray(r), inverse(inv), tmin(lo), tmax(hi) {
    rtcInitIntersectContext(&head.base);
  }
  ContextHead head;
  const TracerState* state = nullptr;
  // This thread's arena, looked up on the first tree the ray evaluates: most rays meet
  // only single primitives, and the thread-local lookup cost 1% of a frame (perf).
  mutable CsgArena* arena = nullptr;
  CsgArena& csgArena() const {
    if (!arena) arena = &state->arenas.local();
    return *arena;
  }
  const Ray& ray;
  Vec3 inverse;  // 1 / direction, per axis (±inf along a zero component)
  double tmin = 0.0;
  double tmax = kInf;
  // The best crossing so far: found[bestSlot].in, when bestSolid >= 0. The callbacks
  // have the parts' first spans written into the other slot and take it by flipping
  // bestSlot: copying a crossing the shapes had just written field by field, with wide
  // loads, stalled on store forwarding in crossPart and intersectCallback (perf).
  double bestT = kInf;
  int bestSolid = -1;
  int bestOrder = 0;  // which of its solid's parts (SolidPart::order) it is on
  int bestPart = -1;  // Hit::part
  // Set by crossPart: whether its answer came from the solid's whole tree.
  mutable bool lastWhole = false;
  // A part a shadow ray leaves and cannot meet again (selfPart): never asked.
  int skipPart = -1;
  int bestSlot = 0;
  // Left uninitialised (zeroing them was a quarter of nearest's own time): a slot becomes
  // the best only when crossPart, answering yes, has written all of its `in`. Span is an
  // aggregate, so the byte array holds Span objects implicitly.
  alignas(Span) unsigned char found[2 * sizeof(Span)];
  Span& slot(int i) { return std::launder(reinterpret_cast<Span*>(found))[i]; }
  const Span& slot(int i) const { return std::launder(reinterpret_cast<const Span*>(found))[i]; }
  Hit best() const {
    if (bestSolid < 0) return Hit{};
    return Hit{bestT, bestSolid, bestOrder, slot(bestSlot).in, bestPart};
  }
  Span& scratch() { return slot(bestSlot ^ 1); }
  int occluder = -1;  // the part that stopped an occlusion query
};

// A packet query: each ray's own QueryContext, found by the ray's id (its lane).
constexpr int kPacket = 4;
struct PacketContext {
  PacketContext() {
    rtcInitIntersectContext(&head.base);
    head.packet = true;
  }
  ContextHead head;
  QueryContext* lanes[kPacket] = {};
};

// The world ray in the primitive's unit space (t is unchanged by an affine map).
[[gnu::always_inline]] inline Ray unitRay(const PlacedPrimitive& p, const Ray& ray) {
  return Ray{Vec3(p.unitFromWorld * glm::dvec4(ray.origin, 1.0)),
             Vec3(p.unitFromWorld * glm::dvec4(ray.direction, 0.0))};
}

// Coordinate `row` of p.unitFromWorld × (v, w), summed as glm sums that product,
// (c0 x + c1 y) + (c2 z + c3 w), so that every bit is the same: a plane needs only the
// ray's unit-space height.
double unitCoordinate(const PlacedPrimitive& p, int row, const Vec3& v, double w) {
  const Mat4& m = p.unitFromWorld;
  return (m[0][row] * v.x + m[1][row] * v.y) + (m[2][row] * v.z + m[3][row] * w);
}

// Slab test against a slightly enlarged box: a cheap early exit before the shape.
[[gnu::always_inline]] inline bool overlapsBox(const Ray& r, const Aabb& box, double lo,
                                               double hi) {
  for (int a = 0; a < 3; ++a) {
    const double pad = 1e-9 * (1.0 + box.hi[a] - box.lo[a]);
    const double l = box.lo[a] - pad, h = box.hi[a] + pad;
    if (r.direction[a] == 0.0) {
      if (r.origin[a] < l || r.origin[a] > h) return false;
      continue;
    }
    double t1 = (l - r.origin[a]) / r.direction[a], t2 = (h - r.origin[a]) / r.direction[a];
    if (t1 > t2) std::swap(t1, t2);
    lo = std::max(lo, t1);
    hi = std::min(hi, t2);
    if (lo > hi) return false;
  }
  return true;
}

class InstanceLeaves : public LeafSpans {
 public:
  InstanceLeaves(const std::vector<PlacedPrimitive>& prims, const Ray& ray, const Vec3& inverse)
      : prims_(prims), ray_(ray), inverse_(inverse) {}

  void spans(int primitive, double lo, double hi, SpanList& out) const override {
    const PlacedPrimitive& p = prims_[static_cast<std::size_t>(primitive)];
    if (p.degenerate || !meetsWorldBox(p.worldBox, lo, hi)) return;
    unitSpans(p, primitive, lo, hi, out);
  }

 private:
  void unitSpans(const PlacedPrimitive& p, int primitive, double lo, double hi,
                 SpanList& out) const {
    const Ray local = unitRay(p, ray_);
    if (p.unitBoxFirst && !overlapsBox(local, p.unitBox, lo, hi)) return;
    intersectUnit(p.shape, p.tube, local, primitive, out);
  }

  // The same slab test in world space, on the ray's cached reciprocal direction.
  bool meetsWorldBox(const Aabb& box, double lo, double hi) const {
    return segmentMeetsBox(ray_, inverse_, box, lo, hi);
  }

  const std::vector<PlacedPrimitive>& prims_;
  const Ray& ray_;
  const Vec3& inverse_;
};

// The solid's first crossing with lo < t < hi.
// The spans of `tree` (over the primitives of `solid`'s instance) overlapping [lo, hi],
// in the query's arena: valid until its next evaluation.
const SpanList& treeSpans(const QueryContext& ctx, int solid, const CsgTree& tree, double lo,
                          double hi) {
  const TracerState& st = *ctx.state;
  const PlacedSolid& s = st.solids[static_cast<std::size_t>(solid)];
  const InstanceLeaves leaves(st.instances[static_cast<std::size_t>(s.instance)], ctx.ray,
                              ctx.inverse);
  return evaluateCsg(tree, leaves, lo, hi, ctx.csgArena());
}

// The solid's first crossing with lo < t < hi.
bool crossSolid(const QueryContext& ctx, int solid, double lo, double hi, Boundary& out) {
  const PlacedSolid& s = ctx.state->solids[static_cast<std::size_t>(solid)];
  const Boundary* b = firstCrossing(treeSpans(ctx, solid, *s.tree, lo, hi), lo, hi);
  if (!b) return false;
  out = *b;
  return true;
}

// The first span of a part that is one primitive, as evaluateCsg would give it for the
// part, bit for bit: straight from the shape on the ray carried into unit space, with
// no tree walk, leaf source or span list (the machinery around a shape was about as
// dear as the shape itself: perf, issue 11). A plane needs only the ray's unit-space
// height. No world-box test when Embree has just met the part (`fromEmbree`): Embree
// has found the ray crossing the box of the BVH leaf holding it, and testing the
// primitive's own box again rejected too few rays to pay (docs/render.md, Performance);
// the box is only ever a conservative early exit.
bool primitiveFirstSpan(const QueryContext& ctx, const SolidPart& part, double lo, double hi,
                        Span& out, bool fromEmbree) {
  const PlacedPrimitive& p = *part.primitive;
  if (p.degenerate) return false;
  if (!fromEmbree && !segmentMeetsBox(ctx.ray, ctx.inverse, p.worldBox, lo, hi)) return false;
  if (p.shape == Shape::Plane)
    return firstPlaneSpan(unitCoordinate(p, 1, ctx.ray.origin, 1.0),
                          unitCoordinate(p, 1, ctx.ray.direction, 0.0), part.leaf, lo, hi,
                          kSpanEpsilon, out);
  const Ray local = unitRay(p, ctx.ray);
  if (p.unitBoxFirst && !overlapsBox(local, p.unitBox, lo, hi)) return false;
  return firstUnitSpan(p.shape, p.tube, local, part.leaf, lo, hi, kSpanEpsilon, out);
}

// The first span of the part overlapping [lo, hi], as evaluateCsg would give it (see
// primitiveFirstSpan for `fromEmbree`).
bool firstSpan(const QueryContext& ctx, const SolidPart& part, double lo, double hi, Span& out,
               bool fromEmbree = false) {
  if (part.primitive) return primitiveFirstSpan(ctx, part, lo, hi, out, fromEmbree);
  const SpanList& spans = treeSpans(ctx, part.solid, part.tree, lo, hi);
  if (spans.empty()) return false;
  out = spans.front();
  return true;
}

bool inside(const Aabb& box, const Vec3& p) {
  return p.x >= box.lo.x && p.y >= box.lo.y && p.z >= box.lo.z && p.x <= box.hi.x &&
         p.y <= box.hi.y && p.z <= box.hi.z;
}

// The first crossing with lo < t < hi of the part's solid that the part can vouch for,
// written to own.in (`own` is the caller's scratch, so that the crossing is not copied):
// the part's first entry, when the ray at lo is outside every part of the solid;
// otherwise (the ray starts inside the solid: rare) the whole solid's first crossing
// from its full tree. Sets `order` to the part the crossing is on (0 for the full tree,
// which settles its own ties). Either way the answer is what the whole tree gives:
// the solid's first crossing is the earliest first entry of its parts, ties going to
// the leftmost, which is how the Embree callbacks compare them. `fromEmbree`: called
// back by Embree for this part (firstSpan).
bool crossPart(const QueryContext& ctx, int part, double lo, double hi, Span& own, int& order,
               bool fromEmbree) {
  const TracerState& st = *ctx.state;
  const SolidPart& sp = st.parts[static_cast<std::size_t>(part)];
  if (!firstSpan(ctx, sp, lo, hi, own, fromEmbree)) return false;
  ctx.lastWhole = false;
  auto whole = [&] {
    order = 0;
    ctx.lastWhole = true;
    return crossSolid(ctx, sp.solid, lo, hi, own.in);
  };
  if (own.in.t <= lo) return whole();
  if (!(own.in.t < hi)) return false;
  if (sp.partCount > 1) {
    const Vec3 start = ctx.ray.origin + lo * ctx.ray.direction;
    for (int q = sp.firstPart; q < sp.firstPart + sp.partCount; ++q) {
      const SolidPart& other = st.parts[static_cast<std::size_t>(q)];
      if (q == part || !inside(other.worldBounds, start)) continue;
      Span theirs;
      if (firstSpan(ctx, other, lo, hi, theirs) && theirs.in.t <= lo) return whole();
    }
  }
  order = sp.order;
  return true;
}

// std::nextafter(t, +inf), done on the bits as roundUp is: a libm call in every
// callback after the first hit otherwise.
double nextUp(double t) {
  if (std::isnan(t) || t == kInf) return t;
  if (t == 0.0) return std::numeric_limits<double>::denorm_min();
  const auto bits = std::bit_cast<std::uint64_t>(t);
  return std::bit_cast<double>(t > 0.0 ? bits + 1u : bits - 1u);
}

// The float after t rounded to float: std::nextafter(float(t), +inf), done on the bits
// (the libm call was 1% of a frame). Positive floats step up by one ulp as integers,
// negative ones step down; both zeros go to the smallest positive float.
float roundUp(double t) {
  if (std::isinf(t)) return std::numeric_limits<float>::infinity();
  const float f = static_cast<float>(t);
  if (std::isnan(f) || f == std::numeric_limits<float>::infinity()) return f;
  if (f == 0.0f) return std::numeric_limits<float>::denorm_min();
  const auto bits = std::bit_cast<std::uint32_t>(f);
  return std::bit_cast<float>(f > 0.0f ? bits + 1u : bits - 1u);
}

// The part's box, padded so that Embree's single-precision traversal (the ray's origin
// and direction rounded to float) never culls a part the double-precision ray meets.
void boundsCallback(const RTCBoundsFunctionArguments* args) {
  const auto* set = static_cast<const PartSet*>(args->geometryUserPtr);
  const Aabb& b = set->state->parts[static_cast<std::size_t>(set->parts[args->primID])].worldBounds;
  const double reach = std::max(glm::length(b.lo), glm::length(b.hi));
  const double pad = 1e-4 * (1.0 + reach);
  args->bounds_o->lower_x = static_cast<float>(b.lo.x - pad);
  args->bounds_o->lower_y = static_cast<float>(b.lo.y - pad);
  args->bounds_o->lower_z = static_cast<float>(b.lo.z - pad);
  args->bounds_o->upper_x = static_cast<float>(b.hi.x + pad);
  args->bounds_o->upper_y = static_cast<float>(b.hi.y + pad);
  args->bounds_o->upper_z = static_cast<float>(b.hi.z + pad);
}

// Lane i of the callback's N rays meeting the part: the part's crossing offered to that
// ray's query.
void intersectLane(QueryContext* ctx, const RTCIntersectFunctionNArguments* args, unsigned i) {
  const unsigned N = args->N;
  const auto* set = static_cast<const PartSet*>(args->geometryUserPtr);
  const int part = set->parts[args->primID];
  const int solid = ctx->state->parts[static_cast<std::size_t>(part)].solid;
  // Equal t: the lower-numbered solid wins, and within a solid the leftmost part,
  // whatever order Embree visits them in.
  const double hi = ctx->bestSolid < 0 ? ctx->tmax : nextUp(ctx->bestT);
  Span& found = ctx->scratch();
  int order = 0;
  if (!crossPart(*ctx, part, ctx->tmin, hi, found, order, true)) return;
  const Boundary& b = found.in;
  if (ctx->bestSolid >= 0 && !(b.t < ctx->bestT || solid < ctx->bestSolid ||
                               (solid == ctx->bestSolid && order < ctx->bestOrder)))
    return;
  ctx->bestT = b.t;
  ctx->bestSolid = solid;
  ctx->bestOrder = order;
  ctx->bestPart = ctx->lastWhole ? -1 : part;
  ctx->bestSlot ^= 1;  // found is now the best
  RTCRayN* ray = RTCRayHitN_RayN(args->rayhit, N);
  RTCHitN* hit = RTCRayHitN_HitN(args->rayhit, N);
  RTCRayN_tfar(ray, N, i) = roundUp(b.t);
  // Only tfar steers Embree; the crossing itself is the query's (nearest reads ctx, not
  // the Embree hit), so no normal is rounded to float for Embree's Ng.
  RTCHitN_primID(hit, N, i) = args->primID;
  RTCHitN_geomID(hit, N, i) = set->geomID;
  RTCHitN_instID(hit, N, i, 0) = args->context->instID[0];
}

// Calls lane(query, i) for each live ray i of a callback's N: the one ray of an
// rtcIntersect1 or rtcOccluded1, or each valid lane of a packet, whose query its id names.
template <typename Args, typename Lane>
void forEachLane(const Args* args, RTCRayN* rays, const Lane& lane) {
  if (!reinterpret_cast<const ContextHead*>(args->context)->packet) {
    if (args->N == 1 && args->valid[0]) lane(reinterpret_cast<QueryContext*>(args->context), 0u);
    return;
  }
  const auto* packet = reinterpret_cast<const PacketContext*>(args->context);
  for (unsigned i = 0; i < args->N; ++i) {
    if (!args->valid[i]) continue;
    const unsigned id = RTCRayN_id(rays, args->N, i);
    if (id < kPacket && packet->lanes[id]) lane(packet->lanes[id], i);
  }
}

void intersectCallback(const RTCIntersectFunctionNArguments* args) {
  forEachLane(args, RTCRayHitN_RayN(args->rayhit, args->N),
              [&](QueryContext* ctx, unsigned i) { intersectLane(ctx, args, i); });
}

// Lane i of the callback's N shadow rays meeting the part: whether it stops that ray.
void occludedLane(QueryContext* ctx, const RTCOccludedFunctionNArguments* args, unsigned i) {
  const auto* set = static_cast<const PartSet*>(args->geometryUserPtr);
  int order = 0;
  const int part = set->parts[args->primID];
  if (part == ctx->skipPart) return;
  if (crossPart(*ctx, part, ctx->tmin, ctx->tmax, ctx->scratch(), order, true)) {
    RTCRayN_tfar(args->ray, args->N, i) = -std::numeric_limits<float>::infinity();
    ctx->occluder = part;
  }
}

void occludedCallback(const RTCOccludedFunctionNArguments* args) {
  forEachLane(args, args->ray, [&](QueryContext* ctx, unsigned i) { occludedLane(ctx, args, i); });
}

// Fills the Embree ray in place with three 16-byte stores. Embree reads it back with
// 16-byte loads, and a ray built field by field from 4-byte stores (and copied) stalled
// each of those loads on store forwarding: a third of shade's own time (perf, issue 11).
void fillEmbreeRay(RTCRay& r, const Ray& ray, double tmax) {
  using Floats = float __attribute__((vector_size(16)));
  using Words = std::uint32_t __attribute__((vector_size(16)));
  static_assert(offsetof(RTCRay, org_x) == 0 && offsetof(RTCRay, tnear) == 12 &&
                offsetof(RTCRay, dir_x) == 16 && offsetof(RTCRay, time) == 28 &&
                offsetof(RTCRay, tfar) == 32 && offsetof(RTCRay, mask) == 36 &&
                offsetof(RTCRay, id) == 40 && offsetof(RTCRay, flags) == 44);
  const Floats org = {static_cast<float>(ray.origin.x), static_cast<float>(ray.origin.y),
                      static_cast<float>(ray.origin.z), 0.0f};  // tnear 0: the callbacks
                                                                // apply the exact tmin
  const Floats dir = {static_cast<float>(ray.direction.x), static_cast<float>(ray.direction.y),
                      static_cast<float>(ray.direction.z), 0.0f};  // time 0
  const Words rest = {std::bit_cast<std::uint32_t>(roundUp(tmax)), 0xffffffffu, 0u, 0u};
  std::memcpy(&r.org_x, &org, sizeof org);
  std::memcpy(&r.dir_x, &dir, sizeof dir);
  std::memcpy(&r.tfar, &rest, sizeof rest);
}

// Rays cast by this thread; render() counts each primary sample's share.
thread_local std::uint64_t tlRays = 0;
// The last frame this thread's current sample stays valid through (frame_reuse.h).
thread_local int tlValidThrough = 0;

// Lowers the sample's validity to before the first frame whose watched box the stretch
// lo <= t <= hi of the ray meets: from that frame on, this query's answer could differ.
void watchSegment(const TracerState& st, const Ray& ray, const Vec3& inverse, double lo,
                  double hi) {
  if (!segmentMeetsBox(ray, inverse, st.watchBox, lo, hi)) return;
  const std::vector<WatchedBox>& boxes = st.watch.boxes;
  for (const TracerState::WatchGroup& g : st.watchGroups) {
    // In the order of frame: a box of a later frame than the validity cannot lower it.
    if (boxes[g.begin].frame > tlValidThrough) return;
    if (!segmentMeetsBox(ray, inverse, g.box, lo, hi)) continue;
    for (std::size_t i = g.begin; i < g.end; ++i) {
      if (boxes[i].frame > tlValidThrough) return;
      if (segmentMeetsBox(ray, inverse, boxes[i].box, lo, hi)) {
        tlValidThrough = boxes[i].frame - 1;
        return;
      }
    }
  }
}

// `inverse`: 1 / ray.direction.
Hit nearest(const TracerState& st, RTCScene scene, const Ray& ray, const Vec3& inverse, double tmin,
            double tmax) {
  ++tlRays;
  QueryContext ctx(st, ray, inverse, tmin, tmax);
  if (!scene) {
    if (!st.watch.boxes.empty()) watchSegment(st, ray, ctx.inverse, tmin, tmax);
    return ctx.best();
  }
  RTCRayHit rh;
  fillEmbreeRay(rh.ray, ray, tmax);
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(scene, &ctx.head.base, &rh);
  // Up to the crossing found: a changed solid beyond it cannot change the answer.
  if (!st.watch.boxes.empty()) watchSegment(st, ray, ctx.inverse, tmin, std::min(ctx.bestT, tmax));
  return ctx.best();
}

// Work done for one sample (a packet's lane, or a ray alone): the rays it casts added to
// its tally, and its validity swapped in and out of the thread's counters around it.
template <typename Work>
auto asLane(SampleTally& lane, const Work& work) {
  const std::uint64_t before = tlRays;
  tlValidThrough = lane.validThrough;
  struct Restore {
    SampleTally& lane;
    std::uint64_t before;
    ~Restore() {
      lane.rays += tlRays - before;
      lane.validThrough = tlValidThrough;
    }
  } restore{lane, before};
  return work();
}

// Lane k of a packet's Embree rays: `ray` in float, from t = 0 (the callbacks apply the
// exact tmin) to tfar, its id k naming its query (PacketContext).
void fillPacketLane(RTCRay4& r, int k, const Ray& ray, float tfar) {
  r.org_x[k] = static_cast<float>(ray.origin.x);
  r.org_y[k] = static_cast<float>(ray.origin.y);
  r.org_z[k] = static_cast<float>(ray.origin.z);
  r.tnear[k] = 0.0f;
  r.dir_x[k] = static_cast<float>(ray.direction.x);
  r.dir_y[k] = static_cast<float>(ray.direction.y);
  r.dir_z[k] = static_cast<float>(ray.direction.z);
  r.time[k] = 0.0f;
  r.tfar[k] = tfar;
  r.mask[k] = 0xffffffffu;
  r.id[k] = static_cast<unsigned>(k);
  r.flags[k] = 0;
}

// The nearest hits of `count` (at most kPacket) rays from t = 0, through Embree as one
// packet (rtcIntersect4): each ray gets what nearest() gives it alone, the same callbacks
// deciding its crossing (their ties do not depend on the order Embree offers parts in),
// and is counted and watched as nearest() does, in its sample's tally (`lanes`).
void nearestPacket(const TracerState& st, const Ray* rays, const Vec3* inverses, int count,
                   SampleTally* lanes, Hit* hits) {
  alignas(QueryContext) unsigned char storage[kPacket * sizeof(QueryContext)];
  auto* contexts = reinterpret_cast<QueryContext*>(storage);
  PacketContext packet;
  for (int k = 0; k < count; ++k)
    packet.lanes[k] = new (&contexts[k]) QueryContext(st, rays[k], inverses[k], 0.0, kInf);
  alignas(16) RTCRayHit4 rh;
  alignas(16) int valid[kPacket];
  for (int k = 0; k < kPacket; ++k) {
    const bool on = k < count;
    valid[k] = on ? -1 : 0;
    fillPacketLane(rh.ray, k, rays[on ? k : 0], std::numeric_limits<float>::infinity());
    rh.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
    rh.hit.primID[k] = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
  }
  rtcIntersect4(valid, st.rtcScene, &packet.head.base, &rh);
  for (int k = 0; k < count; ++k) {
    hits[k] = contexts[k].best();
    contexts[k].~QueryContext();
    asLane(lanes[k], [&] {
      ++tlRays;
      if (!st.watch.boxes.empty()) watchSegment(st, rays[k], inverses[k], 0.0, hits[k].t);
    });
  }
}

// The opaque part that last stopped this thread's shadow rays toward each light (-1:
// none), asked before the scene is (POV-Ray's shadow cache): neighbouring shadow rays
// toward one light are mostly stopped by the same thing. The answer is the same either
// way, a yes or no: what the cached part stops, Embree's query would stop too (its
// boxes are padded never to cull what the double-precision ray meets), so the picture
// does not depend on which rays a thread traced before.
struct ShadowCache {
  static constexpr std::size_t kLights = 16;  // further lights are not cached
  std::uint64_t tracer = 0;
  int part[kLights];
};
thread_local ShadowCache tlShadowCache;

std::atomic<std::uint64_t> nextTracerId{1};

// What a shadow ray's first steps settle: stopped, lit, or a question for Embree.
enum class ShadowStep { Stopped, Lit, AskEmbree };

// occluded()'s steps before Embree: the ray counted and watched, then the part that last
// stopped this thread's rays toward the light, then the planes. `cached` is set to the
// light's cache slot (null: not cached), for the caller to note what Embree finds.
ShadowStep occludedBeforeEmbree(const TracerState& st, std::size_t light, QueryContext& ctx,
                                int*& cached) {
  ++tlRays;
  cached = nullptr;
  // The whole stretch: what lets light through is walked only along it (transmittance).
  if (!st.watch.boxes.empty()) watchSegment(st, ctx.ray, ctx.inverse, ctx.tmin, ctx.tmax);
  if (!st.opaqueScene) return ShadowStep::Lit;
  ShadowCache& cache = tlShadowCache;
  if (cache.tracer != st.id) {
    cache.tracer = st.id;
    std::fill(std::begin(cache.part), std::end(cache.part), -1);
  }
  cached = light < ShadowCache::kLights ? &cache.part[light] : nullptr;
  if (cached && *cached >= 0 && *cached != ctx.skipPart) {
    int order = 0;
    if (crossPart(ctx, *cached, ctx.tmin, ctx.tmax, ctx.scratch(), order, false))
      return ShadowStep::Stopped;
    *cached = -1;  // a lit stretch: do not ask it again until something stops a ray
  }
  for (const int plane : st.opaquePlanes) {
    int order = 0;
    if (plane == ctx.skipPart) continue;
    if (crossPart(ctx, plane, ctx.tmin, ctx.tmax, ctx.scratch(), order, false)) {
      if (cached) *cached = plane;
      return ShadowStep::Stopped;
    }
  }
  return ShadowStep::AskEmbree;
}

// Whether the opaque solids stop the ray between tmin and tmax, for light `light`'s
// shadow ray (its index into the scene's lights); `inverse`: 1 / ray.direction. Part
// `skip` (selfPart; -1: none) is not asked.
bool occluded(const TracerState& st, std::size_t light, const Ray& ray, const Vec3& inverse,
              double tmin, double tmax, int skip) {
  QueryContext ctx(st, ray, inverse, tmin, tmax);
  ctx.skipPart = skip;
  int* cached = nullptr;
  switch (occludedBeforeEmbree(st, light, ctx, cached)) {
    case ShadowStep::Stopped:
      return true;
    case ShadowStep::Lit:
      return false;
    case ShadowStep::AskEmbree:
      break;
  }
  RTCRay r;
  fillEmbreeRay(r, ray, tmax);
  rtcOccluded1(st.opaqueScene, &ctx.head.base, &r);
  if (!(r.tfar < 0.0f)) return false;
  if (cached) *cached = ctx.occluder;
  return true;
}

// occluded() for the shadow rays toward one light from up to kPacket points at once:
// stopped[k] for each wanted[k] (rays from kSurfaceEpsilon to distances[k]). What the
// cache and the planes do not settle goes through Embree as one packet (rtcOccluded4).
void occludedPacket(const TracerState& st, std::size_t light, const Ray* rays, const Vec3* inverses,
                    const double* distances, const int* skips, const bool* wanted, int count,
                    SampleTally* lanes, bool* stopped) {
  alignas(QueryContext) unsigned char storage[kPacket * sizeof(QueryContext)];
  auto* contexts = reinterpret_cast<QueryContext*>(storage);
  PacketContext packet;
  int* cached = nullptr;
  alignas(16) int valid[kPacket] = {0, 0, 0, 0};
  int asked = 0;
  for (int k = 0; k < count; ++k) {
    stopped[k] = false;
    if (!wanted[k]) continue;
    QueryContext* ctx =
        new (&contexts[k]) QueryContext(st, rays[k], inverses[k], kSurfaceEpsilon, distances[k]);
    ctx->skipPart = skips[k];
    const ShadowStep step =
        asLane(lanes[k], [&] { return occludedBeforeEmbree(st, light, *ctx, cached); });
    if (step == ShadowStep::AskEmbree) {
      packet.lanes[k] = ctx;
      valid[k] = -1;
      ++asked;
    } else {
      stopped[k] = step == ShadowStep::Stopped;
      ctx->~QueryContext();
    }
  }
  if (asked == 0) return;
  alignas(16) RTCRay4 r;
  for (int k = 0; k < kPacket; ++k)
    fillPacketLane(r, k, rays[valid[k] ? k : 0], valid[k] ? roundUp(distances[k]) : 0.0f);
  rtcOccluded4(valid, st.opaqueScene, &packet.head.base, &r);
  for (int k = 0; k < count; ++k) {
    if (!valid[k]) continue;
    stopped[k] = r.tfar[k] < 0.0f;
    if (stopped[k] && cached) *cached = contexts[k].occluder;
    contexts[k].~QueryContext();
  }
}

// ---------------------------------------------------------------- shading

double luminanceMax(const Rgb& c) {
  return std::max({c.r, c.g, c.b});
}

Vec3 reflectDir(const Vec3& d, const Vec3& n) {
  return d - 2.0 * glm::dot(d, n) * n;
}

// Refraction of unit d through unit n (facing against d) with eta = n1 / n2; false on
// total internal reflection.
bool refractDir(const Vec3& d, const Vec3& n, double eta, Vec3& out) {
  const double cosi = -glm::dot(d, n);
  const double k = 1.0 - eta * eta * (1.0 - cosi * cosi);
  if (k < 0.0) return false;
  out = glm::normalize(eta * d + (eta * cosi - std::sqrt(k)) * n);
  return true;
}

Rgb sampleTexture(const Image& img, double u, double v, bool wrapV) {
  const double x = u * img.width - 0.5, y = v * img.height - 0.5;
  const double fx = std::floor(x), fy = std::floor(y);
  const double ax = x - fx, ay = y - fy;
  auto wrap = [](long i, int n) { return static_cast<int>(((i % n) + n) % n); };
  auto at = [&](long i, long j) {
    const int xi = wrap(i, img.width);
    const int yj =
        wrapV ? wrap(j, img.height) : static_cast<int>(std::clamp<long>(j, 0, img.height - 1));
    return Rgb(pixelAt(img, xi, yj));
  };
  const long i = static_cast<long>(fx), j = static_cast<long>(fy);
  return (1 - ay) * ((1 - ax) * at(i, j) + ax * at(i + 1, j)) +
         ay * ((1 - ax) * at(i, j + 1) + ax * at(i + 1, j + 1));
}

Rgb textureColour(const TracerState& st, const PlacedSolid& solid, const PlacedPrimitive& prim,
                  const Vec3& local) {
  const Image& img = *st.textures[static_cast<std::size_t>(solid.texture)];
  TextureMapping mapping = solid.material.mapping;
  if (mapping == TextureMapping::automatic)
    mapping = prim.shape == Shape::Plane ? TextureMapping::planar : TextureMapping::spherical;
  if (mapping == TextureMapping::spherical) {
    const double len = glm::length(local);
    const double u = 0.5 + std::atan2(local.x, -local.z) / (2.0 * std::numbers::pi);
    const double lat = len > 0.0 ? std::asin(std::clamp(local.y / len, -1.0, 1.0)) : 0.0;
    return sampleTexture(img, u, 0.5 - lat / std::numbers::pi, false);
  }
  if (prim.shape == Shape::Plane)
    return sampleTexture(img, local.x - std::floor(local.x), -local.z - std::floor(-local.z), true);
  const Aabb& b = prim.unitBox;
  const double u = std::clamp((local.x - b.lo.x) / (b.hi.x - b.lo.x), 0.0, 1.0);
  const double v = std::clamp((b.hi.y - local.y) / (b.hi.y - b.lo.y), 0.0, 1.0);
  return sampleTexture(img, u, v, false);
}

// What the translucent solids let through along a shadow ray the opaque ones do not stop.
Rgb throughTranslucent(const TracerState& st, const Ray& ray, const Vec3& inverse,
                       double distance) {
  const Vec3& toLight = ray.direction;
  if (!st.translucentScene) return Rgb(1.0);
  Rgb through(1.0);
  double tmin = kSurfaceEpsilon, enteredAt = 0.0;
  for (int i = 0; i < 64; ++i) {
    // Most of these rays pass nowhere near a translucent solid: the boxes, padded as the
    // parts' are, settle them before a query is set up (6% of the pov_compare still went
    // to this walk; perf). Counted as cast all the same.
    if (!segmentMeetsBox(ray, inverse, st.translucentBox, tmin, distance)) {
      ++tlRays;
      return through;
    }
    const Hit h = nearest(st, st.translucentScene, ray, inverse, tmin, distance);
    if (h.solid < 0) return through;
    const PlacedSolid& s = st.solids[static_cast<std::size_t>(h.solid)];
    const Material& m = s.material;
    if (m.translucency <= 0.0) return Rgb(0.0);
    const PlacedPrimitive& prim = st.instances[static_cast<std::size_t>(s.instance)]
                                              [static_cast<std::size_t>(h.boundary.leaf)];
    const Vec3 n = prim.normalToWorld * h.boundary.normal;
    if (glm::dot(n, toLight) < 0.0) {  // entering
      through *= m.translucency * vec(m.colour);
      enteredAt = h.t;
    } else {
      through *= std::exp(-m.attenRate * (h.t - enteredAt));
    }
    if (luminanceMax(through) <= 0.0) return Rgb(0.0);
    tmin = h.t + kSurfaceEpsilon;
  }
  return through;
}

// What a shadow ray from p toward a light lets through: 0 behind an opaque solid; a
// translucent one passes its translucency × colour, attenuated along its inside. The
// opaque solids are asked first, with a query that stops at anything it meets; only
// the rays they let through walk the translucent solids crossing by crossing (in the
// order of t, as before, so the products round the same way).
Rgb transmittance(const TracerState& st, std::size_t light, const Vec3& p, const Vec3& toLight,
                  double distance, int skip) {
  const Ray ray{p, toLight};
  // Once for every query along the ray: three divisions each otherwise.
  const Vec3 inverse = 1.0 / toLight;
  if (occluded(st, light, ray, inverse, kSurfaceEpsilon, distance, skip)) return Rgb(0.0);
  return throughTranslucent(st, ray, inverse, distance);
}

// A light's colour × intensity × spot cone at p, before shadowing; sets the unit
// direction and the distance to the light.
Rgb lightArriving(const Light& light, const Vec3& p, Vec3& toLight, double& distance) {
  if (light.type == LightType::Infinite) {
    toLight = -glm::normalize(light.direction);
    distance = kInf;
  } else {
    const Vec3 d = light.origin - p;
    distance = glm::length(d);
    if (distance <= 0.0) {  // a light on the point: no direction, no light
      toLight = Vec3(0.0);
      return Rgb(0.0);
    }
    toLight = d / distance;
  }
  Rgb arriving = light.colour * light.intensity;
  if (light.type == LightType::Spot) {
    const double cosAngle = glm::dot(-toLight, glm::normalize(light.direction));
    const double half = glm::radians(0.5 * light.spotAngle);
    const double outer = std::cos(half);
    const double inner = std::cos(half * (1.0 - std::clamp(light.spotSoftness, 0.0, 1.0)));
    double w;
    if (cosAngle <= outer) {
      w = 0.0;
    } else if (cosAngle >= inner) {
      w = 1.0;
    } else {
      const double x = (cosAngle - outer) / (inner - outer);
      w = x * x * (3.0 - 2.0 * x);
    }
    arriving *= w;
  }
  return arriving;
}

Rgb traceRay(const TracerState& st, const RenderSettings& rs, const Ray& ray, double tmin,
             int depth, double weight, Medium medium);

// What a mirror-reflected or refracted ray adds: its material share × the surface colour
// × what it sees, `trace(weight)` for the ray's own weight. Nothing when no bounce is left
// (`more` false) or the ray would add less than the settings' minWeight.
template <typename Trace>
Rgb bounce(const RenderSettings& rs, bool more, double share, const Rgb& base, double weight,
           const Trace& trace) {
  if (!more || share <= 0.0) return Rgb(0.0);
  const double w = weight * share * luminanceMax(base);
  if (w <= rs.minWeight) return Rgb(0.0);
  return share * base * trace(w);
}

// Where a ray meets a solid: the point, the unit normal, whether the ray enters there,
// and the surface's colour (its texture applied).
struct SurfacePoint {
  const PlacedSolid* solid = nullptr;
  Vec3 p{0.0};
  Vec3 n{0.0};
  bool entering = false;
  Rgb base{0.0};
  // The normal on the ray's side: a ray starting inside an opaque solid sees its inside.
  Vec3 facing() const { return entering ? n : -n; }
};

SurfacePoint surfaceAt(const TracerState& st, const Ray& ray, const Hit& hit) {
  SurfacePoint sp;
  sp.solid = &st.solids[static_cast<std::size_t>(hit.solid)];
  const PlacedSolid& solid = *sp.solid;
  const PlacedPrimitive& prim = st.instances[static_cast<std::size_t>(solid.instance)]
                                            [static_cast<std::size_t>(hit.boundary.leaf)];
  const Vec3& d = ray.direction;
  sp.p = ray.origin + hit.t * d;
  const Vec3 n = prim.normalToWorld * hit.boundary.normal;
  const double nl = glm::length(n);
  sp.n = nl > 0.0 ? n / nl : -d;
  sp.entering = glm::dot(d, sp.n) < 0.0;
  sp.base = vec(solid.material.colour);
  if (solid.texture >= 0) {
    const Vec3 local = Vec3(prim.unitFromWorld * glm::dvec4(sp.p, 1.0));
    sp.base *= textureColour(st, solid, prim, local);
  }
  return sp;
}

// Light li at p before its shadow; false when it adds nothing there (the surface faces
// away, or the light is dark or its spot cone misses p).
bool lightReaches(const TracerState& st, std::size_t li, const Vec3& p, const Vec3& facing,
                  Vec3& toLight, double& distance, Rgb& arriving, double& cosine) {
  arriving = lightArriving(st.scene.lights[li], p, toLight, distance);
  cosine = glm::dot(facing, toLight);
  return cosine > 0.0 && luminanceMax(arriving) > 0.0;
}

// What a light adds per unit arriving: diffuse and the Phong highlight seen along d.
Rgb lightResponse(const Material& m, const Rgb& base, const Vec3& facing, const Vec3& d,
                  const Vec3& toLight, double cosine) {
  Rgb response = m.surface * cosine * base;
  if (m.reflection > 0.0) {
    const double highlight = glm::dot(reflectDir(-toLight, facing), -d);
    if (highlight > 0.0) response += Rgb(m.reflection * std::pow(highlight, m.shininess));
  }
  return response;
}

// `colour` with what the mirror-reflected and then the refracted ray from the surface
// add, in that order (the sums round as shade's always have).
Rgb bounces(const TracerState& st, const RenderSettings& rs, const Ray& ray, const SurfacePoint& sp,
            int depth, double weight, Medium medium, Rgb colour) {
  const Material& m = sp.solid->material;
  const Vec3& d = ray.direction;
  const Vec3 facing = sp.facing();
  const bool more = depth < rs.maxDepth;
  const Ray mirrored{sp.p, reflectDir(d, facing)};
  colour += bounce(rs, more, m.mirror, sp.base, weight, [&](double w) {
    return traceRay(st, rs, mirrored, kSurfaceEpsilon, depth + 1, w, medium);
  });
  colour += bounce(rs, more, m.translucency, sp.base, weight, [&](double w) {
    Vec3 dir;
    if (!refractDir(d, facing, 1.0 / m.refraction, dir))  // total internal reflection
      return traceRay(st, rs, mirrored, kSurfaceEpsilon, depth + 1, w, medium);
    return traceRay(st, rs, Ray{sp.p, dir}, kSurfaceEpsilon, depth + 1, w,
                    Medium{true, m.attenRate});
  });
  return colour;
}

// The part a shadow ray from the hit leaves and cannot meet again, or -1: the ray
// entered the part there (the shadow rays that matter go out through the side it came
// in by), and the part is one convex primitive (sphere, ellipsoid, cube, cylinder,
// plane), so a line leaving it never comes back. Asking it anyway could only find
// crossings a rounding's width from t = 0, which kSurfaceEpsilon is there to drop: two
// fifths of the shape tests of pov_compare's still (4.59 million to 2.82 million; every
// picture the same). A ray that started inside its solid has no part (Hit::part -1).
int selfPart(const TracerState& st, const Hit& hit, bool entering) {
  if (!entering || hit.part < 0) return -1;
  const PlacedPrimitive* p = st.parts[static_cast<std::size_t>(hit.part)].primitive;
  if (!p) return -1;
  switch (p->shape) {
    case Shape::Sphere:
    case Shape::Ellipsoid:
    case Shape::Cube:
    case Shape::Cylinder:
    case Shape::Plane:
      return hit.part;
    case Shape::Cone:  // convex, but its quadric can give two spans where it is thin
    case Shape::Torus:
      break;
  }
  return -1;
}

Rgb shade(const TracerState& st, const RenderSettings& rs, const Ray& ray, const Hit& hit,
          int depth, double weight, Medium medium) {
  const SurfacePoint sp = surfaceAt(st, ray, hit);
  const int skip = selfPart(st, hit, sp.entering);
  const Material& m = sp.solid->material;
  const Vec3& d = ray.direction;
  const Vec3& p = sp.p;

  // Inside a translucent solid, meeting its surface: only the way out (or back in).
  if (!sp.entering && medium.inside) {
    if (depth >= rs.maxDepth) return Rgb(0.0);
    const Vec3 inward = -sp.n;
    Vec3 dir;
    const Medium air;
    if (refractDir(d, inward, m.refraction, dir))
      return traceRay(st, rs, Ray{p, dir}, kSurfaceEpsilon, depth + 1, weight, air);
    return traceRay(st, rs, Ray{p, reflectDir(d, inward)}, kSurfaceEpsilon, depth + 1, weight,
                    medium);
  }

  const Vec3 facing = sp.facing();
  Rgb colour = st.scene.ambient * m.surface * sp.base;
  for (std::size_t li = 0; li < st.scene.lights.size(); ++li) {
    Vec3 toLight;
    double distance, cosine;
    Rgb arriving;
    if (!lightReaches(st, li, p, facing, toLight, distance, arriving, cosine)) continue;
    arriving *= transmittance(st, li, p, toLight, distance, skip);
    if (luminanceMax(arriving) <= 0.0) continue;
    colour += arriving * lightResponse(m, sp.base, facing, d, toLight, cosine);
  }
  return bounces(st, rs, ray, sp, depth, weight, medium, colour);
}

// What fog, or the medium the ray travels in, does to the colour it brings from its hit.
Rgb alongTheRay(const TracerState& st, const Hit& hit, Rgb colour, Medium medium) {
  if (medium.inside) {
    colour *= std::exp(-medium.attenRate * hit.t);
  } else if (st.scene.fog.density > 0.0) {
    const double f = std::exp(-st.scene.fog.density * hit.t);
    colour = f * colour + (1.0 - f) * st.scene.background;
  }
  return colour;
}

// shade() and alongTheRay() for up to kPacket camera rays at once (depth 0, in air), each
// light's shadow rays from their hits through Embree as one packet (occludedPacket). Each
// lane gets what it gets alone, its colour summed in the same order.
void shadeCameraPacket(const TracerState& st, const RenderSettings& rs, const Ray* rays,
                       const Hit* hits, int count, SampleTally* lanes, Rgb* colours) {
  SurfacePoint sps[kPacket];
  Vec3 facings[kPacket];
  int skips[kPacket];
  bool shaded[kPacket] = {};
  for (int k = 0; k < count; ++k) {
    if (hits[k].solid < 0) {
      colours[k] = st.scene.background;
      continue;
    }
    shaded[k] = true;
    sps[k] = surfaceAt(st, rays[k], hits[k]);
    facings[k] = sps[k].facing();
    skips[k] = selfPart(st, hits[k], sps[k].entering);
    colours[k] = st.scene.ambient * sps[k].solid->material.surface * sps[k].base;
  }
  for (std::size_t li = 0; li < st.scene.lights.size(); ++li) {
    Ray shadow[kPacket];
    Vec3 inverses[kPacket];
    double distances[kPacket], cosines[kPacket];
    Rgb arriving[kPacket];
    bool wanted[kPacket] = {}, stopped[kPacket] = {};
    for (int k = 0; k < count; ++k) {
      if (!shaded[k]) continue;
      Vec3 toLight;
      wanted[k] = lightReaches(st, li, sps[k].p, facings[k], toLight, distances[k], arriving[k],
                               cosines[k]);
      if (!wanted[k]) continue;
      shadow[k] = Ray{sps[k].p, toLight};
      inverses[k] = 1.0 / toLight;  // once for every query along the ray
    }
    occludedPacket(st, li, shadow, inverses, distances, skips, wanted, count, lanes, stopped);
    for (int k = 0; k < count; ++k) {
      if (!wanted[k] || stopped[k]) continue;
      arriving[k] *= asLane(
          lanes[k], [&] { return throughTranslucent(st, shadow[k], inverses[k], distances[k]); });
      if (luminanceMax(arriving[k]) <= 0.0) continue;
      colours[k] += arriving[k] * lightResponse(sps[k].solid->material, sps[k].base, facings[k],
                                                rays[k].direction, shadow[k].direction, cosines[k]);
    }
  }
  for (int k = 0; k < count; ++k) {
    if (!shaded[k]) continue;
    colours[k] = asLane(lanes[k], [&] {
      return alongTheRay(st, hits[k],
                         bounces(st, rs, rays[k], sps[k], 0, 1.0, Medium{}, colours[k]), Medium{});
    });
  }
}

Rgb traceRay(const TracerState& st, const RenderSettings& rs, const Ray& ray, double tmin,
             int depth, double weight, Medium medium) {
  const Hit hit = nearest(st, st.rtcScene, ray, 1.0 / ray.direction, tmin, kInf);
  if (hit.solid < 0) return st.scene.background;
  return alongTheRay(st, hit, shade(st, rs, ray, hit, depth, weight, medium), medium);
}

// ---------------------------------------------------------------- preparation

// A world box grown by a millionth of its size and its distance from the origin, far
// more than the rounding of the t values of either box test.
Aabb paddedWorldBox(const Aabb& b) {
  return paddedBox(b, kWorldBoxPad);
}

// A committed Embree scene of one user geometry over `set`'s parts (empty when it has
// none).
RTCScene embreeScene(TracerState& st, PartSet& set) {
  set.state = &st;
  RTCScene scene = rtcNewScene(st.resources->device());
  rtcSetSceneFlags(scene, RTC_SCENE_FLAG_ROBUST);
  if (!set.parts.empty()) {
    RTCGeometry geometry = rtcNewGeometry(st.resources->device(), RTC_GEOMETRY_TYPE_USER);
    rtcSetGeometryUserPrimitiveCount(geometry, static_cast<unsigned>(set.parts.size()));
    rtcSetGeometryUserData(geometry, &set);
    rtcSetGeometryBoundsFunction(geometry, boundsCallback, nullptr);
    rtcSetGeometryIntersectFunction(geometry, intersectCallback);
    rtcSetGeometryOccludedFunction(geometry, occludedCallback);
    rtcCommitGeometry(geometry);
    set.geomID = rtcAttachGeometry(scene, geometry);
    rtcReleaseGeometry(geometry);
  }
  rtcCommitScene(scene);
  return scene;
}

void prepare(TracerState& st) {
  const Scene& sc = st.scene;
  std::map<std::string, int> textureIndex;
  st.instances.resize(sc.instances.size());
  for (std::size_t i = 0; i < sc.instances.size(); ++i) {
    const Instance& inst = sc.instances[i];
    if (inst.model < 0 || inst.model >= static_cast<int>(sc.models.size()))
      throw std::runtime_error(fmt::format("instance {} names model {}, but the scene has {}", i,
                                           inst.model, sc.models.size()));
    const Model& model = sc.models[static_cast<std::size_t>(inst.model)];
    std::vector<Aabb> modelBoxes;
    for (const Primitive& p : model.primitives) {
      const Mat4 worldFromUnit = inst.transform * primitiveMatrix(p);
      PlacedPrimitive placed;
      placed.shape = p.shape;
      placed.tube = p.tube;
      const double det = glm::determinant(worldFromUnit);
      placed.degenerate = !(std::isfinite(det) && det != 0.0);
      if (!placed.degenerate) {
        placed.unitFromWorld = glm::inverse(worldFromUnit);
        placed.normalToWorld = glm::transpose(glm::dmat3(placed.unitFromWorld));
      }
      placed.unitBox = unitBounds(p.shape, p.tube);
      placed.unitBoxFirst =
          p.shape == Shape::Torus || p.shape == Shape::Cylinder || p.shape == Shape::Cone;
      placed.worldBox = paddedWorldBox(transformBounds(worldFromUnit, placed.unitBox));
      modelBoxes.push_back(transformBounds(primitiveMatrix(p), placed.unitBox));
      st.instances[i].push_back(placed);
    }
    for (std::size_t s = 0; s < model.solids.size(); ++s) {
      const Solid& solid = model.solids[s];
      const std::string label = fmt::format("instance {} (model '{}'), solid {}", i, model.name, s);
      std::string why;
      if (!validCsgTree(solid.tree, static_cast<int>(model.primitives.size()), &why))
        throw std::runtime_error(fmt::format("{}: {}", label, why));
      bool empty = false;
      csgBounds(solid.tree, modelBoxes, empty);
      if (empty) continue;
      PlacedSolid placed;
      placed.instance = static_cast<int>(i);
      placed.tree = &solid.tree;
      placed.material = solid.material;
      for (const MaterialOverride& o : inst.overrides) {
        if (o.material == solid.material.name) {
          placed.material = o.replacement;
          break;
        }
      }
      placed.label = label;
      const std::string& file = placed.material.texture;
      if (!file.empty()) {
        auto [it, added] = textureIndex.emplace(file, static_cast<int>(st.textures.size()));
        if (added) {
          std::string error;
          std::shared_ptr<const Image> image = st.resources->texture(file, &error);
          if (!image) throw std::runtime_error(fmt::format("{}: texture: {}", label, error));
          st.textures.push_back(std::move(image));
        }
        placed.texture = it->second;
      }
      placed.firstPart = static_cast<int>(st.parts.size());
      const int solidIndex = static_cast<int>(st.solids.size());
      for (const int node : unionOperands(solid.tree)) {
        SolidPart part;
        part.solid = solidIndex;
        part.tree = subtree(solid.tree, node);
        const Aabb partBox = csgBounds(part.tree, modelBoxes, empty);
        if (empty) continue;  // contributes nothing to the union
        part.order = placed.partCount++;
        part.worldBounds = paddedWorldBox(transformBounds(inst.transform, partBox));
        if (part.tree.nodes.size() == 1) {
          // st.instances[i] is complete: the pointer stays valid.
          part.leaf = part.tree.nodes[0].primitive;
          part.primitive = &st.instances[i][static_cast<std::size_t>(part.leaf)];
        }
        st.parts.push_back(std::move(part));
      }
      for (int k = placed.firstPart; k < placed.firstPart + placed.partCount; ++k) {
        st.parts[static_cast<std::size_t>(k)].firstPart = placed.firstPart;
        st.parts[static_cast<std::size_t>(k)].partCount = placed.partCount;
      }
      st.anyTranslucent = st.anyTranslucent || placed.material.translucency > 0.0;
      st.solids.push_back(std::move(placed));
    }
  }

  for (std::size_t k = 0; k < st.parts.size(); ++k) {
    const bool translucent =
        st.solids[static_cast<std::size_t>(st.parts[k].solid)].material.translucency > 0.0;
    st.allParts.parts.push_back(static_cast<int>(k));
    const PlacedPrimitive* one = st.parts[k].primitive;
    if (translucent)
      st.translucentParts.parts.push_back(static_cast<int>(k));
    else if (one && one->shape == Shape::Plane)
      st.opaquePlanes.push_back(static_cast<int>(k));
    else
      st.opaqueParts.parts.push_back(static_cast<int>(k));
    if (translucent) {
      st.translucentBox.lo = glm::min(st.translucentBox.lo, st.parts[k].worldBounds.lo);
      st.translucentBox.hi = glm::max(st.translucentBox.hi, st.parts[k].worldBounds.hi);
    }
  }
  st.rtcScene = embreeScene(st, st.allParts);
  st.opaqueScene =
      st.anyTranslucent || !st.opaquePlanes.empty() ? embreeScene(st, st.opaqueParts) : st.rtcScene;
  if (st.anyTranslucent) st.translucentScene = embreeScene(st, st.translucentParts);
  // Embree keeps an error code per thread and device: this thread's are this tracer's.
  if (const RTCError code = rtcGetDeviceError(st.resources->device()); code != RTC_ERROR_NONE) {
    const std::string messages = st.resources->takeEmbreeMessages();
    throw std::runtime_error(
        messages.empty() ? fmt::format("Embree error {}", static_cast<int>(code)) : messages);
  }
}

}  // namespace

namespace {

void release(TracerState& st) {
  if (st.opaqueScene && st.opaqueScene != st.rtcScene) rtcReleaseScene(st.opaqueScene);
  if (st.translucentScene) rtcReleaseScene(st.translucentScene);
  if (st.rtcScene) rtcReleaseScene(st.rtcScene);
}

}  // namespace

Tracer::Tracer(const Scene& scene) : Tracer(scene, Watch{}) {}

Tracer::Tracer(const Scene& scene, Watch watch) : Tracer(scene, std::move(watch), nullptr) {}

Tracer::Tracer(const Scene& scene, Watch watch, TraceResources* resources)
    : state_(std::make_unique<TracerState>()) {
  if (!resources) {
    state_->ownResources = std::make_unique<TraceResources>();
    resources = state_->ownResources.get();
  }
  state_->resources = resources;
  state_->id = nextTracerId++;
  state_->scene = scene;
  state_->watch = std::move(watch);
  const std::vector<WatchedBox>& boxes = state_->watch.boxes;
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    if (i % TracerState::kWatchGroup == 0) state_->watchGroups.push_back({.begin = i, .end = i});
    TracerState::WatchGroup& g = state_->watchGroups.back();
    g.box.lo = glm::min(g.box.lo, boxes[i].box.lo);
    g.box.hi = glm::max(g.box.hi, boxes[i].box.hi);
    g.end = i + 1;
    state_->watchBox.lo = glm::min(state_->watchBox.lo, boxes[i].box.lo);
    state_->watchBox.hi = glm::max(state_->watchBox.hi, boxes[i].box.hi);
  }
  try {
    prepare(*state_);
  } catch (...) {
    release(*state_);
    throw;
  }
}

Tracer::~Tracer() {
  release(*state_);
}

Rgb Tracer::trace(const Ray& ray, const RenderSettings& settings) const {
  const Ray unit{ray.origin, glm::normalize(ray.direction)};
  return traceRay(*state_, settings, unit, 0.0, 0, 1.0, Medium{});
}

Image Tracer::render(const RenderSettings& rs, RenderStats* stats, ReusableFrame* kept,
                     int frame) const {
  const CameraFrame camera =
      cameraFrame(state_->scene.camera, std::max(rs.width, 1), std::max(rs.height, 1));
  const TracerState& st = *state_;
  // One sample's camera ray, alone.
  const auto one = [&](double x, double y, SampleTally& tally) {
    return asLane(
        tally, [&] { return traceRay(st, rs, primaryRay(camera, x, y), 0.0, 0, 1.0, Medium{}); });
  };
  return samplePixels(
      rs,
      SampleBatchFunction(
          [&](int count, const double* xs, const double* ys, SampleTally* tallies, Rgb* colours) {
            if (count == 1 || !rs.packets) {
              for (int k = 0; k < count; ++k) colours[k] = one(xs[k], ys[k], tallies[k]);
              return;
            }
            // A pixel's camera rays through Embree together, kPacket at a time; each is
            // counted, watched and shaded as traceRay would, in the samples' order.
            for (int first = 0; first < count; first += kPacket) {
              const int m = std::min(kPacket, count - first);
              Ray rays[kPacket];
              Vec3 inverses[kPacket];
              Hit hits[kPacket];
              for (int k = 0; k < m; ++k) {
                rays[k] = primaryRay(camera, xs[first + k], ys[first + k]);
                inverses[k] = 1.0 / rays[k].direction;
              }
              nearestPacket(st, rays, inverses, m, tallies + first, hits);
              shadeCameraPacket(st, rs, rays, hits, m, tallies + first, colours + first);
            }
          }),
      stats, kept, frame, st.watch.horizon);
}

Image render(const Scene& scene, const RenderSettings& settings) {
  return Tracer(scene).render(settings);
}

}  // namespace ctl::runtime
