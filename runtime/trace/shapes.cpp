#include "runtime/trace/shapes.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <limits>

namespace ctl::runtime {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Boundary crossing(double t, const Vec3& normal, int leaf) {
  return Boundary{t, normal, leaf};
}

// Horner evaluation of the polynomial and its derivative (Coeffs: a std::span, or the
// torus's polynomials below, which overload these).
template <typename Coeffs>
void evaluate(Coeffs c, double x, double& f, double& df) {
  f = 0.0;
  df = 0.0;
  for (std::size_t i = c.size(); i-- > 0;) {
    df = df * x + f;
    f = f * x + c[i];
  }
}

template <typename Coeffs>
double valueAt(Coeffs c, double x) {
  double f = 0.0;
  for (std::size_t i = c.size(); i-- > 0;) f = f * x + c[i];
  return f;
}

// The root in [a, b] of a polynomial monotone there, given f(a) and f(b) differ in
// sign (zero counts as non-negative). Newton steps, falling back to bisection whenever
// a step leaves the bracket; the bracket shrinks every iteration. One pass per step(),
// so that two independent refinements can run side by side and overlap their latencies
// (the torus's two roots about one critical point); refineRoot runs one to the end.
template <typename Coeffs>
struct Refinement {
  double neg, pos, x;  // f(neg) < 0, f(pos) >= 0
  int passes = 0;
  bool done = false;
  Refinement(double a, double b, bool aNegative)
      : neg(aNegative ? a : b), pos(aNegative ? b : a), x(0.5 * (a + b)) {}
  void step(const Coeffs& c) {
    if (passes == 100) {
      done = true;
      return;
    }
    ++passes;
    double f, df;
    evaluate(c, x, f, df);
    if (f == 0.0) {
      done = true;
      return;
    }
    (f < 0.0 ? neg : pos) = x;
    const double lo = std::min(neg, pos), hi = std::max(neg, pos);
    double next = df != 0.0 ? x - f / df : lo - 1.0;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    // Out of the bracket: it is a couple of ulps wide.
    done = next <= lo || next >= hi || std::abs(next - x) <= 1e-15 * std::max(1.0, std::abs(x));
    x = next;
  }
};

template <typename Coeffs>
double refineRoot(const Coeffs& c, double a, double b, bool aNegative) {
  Refinement<Coeffs> r(a, b, aNegative);
  while (!r.done) r.step(c);
  return r.x;
}

// The torus's quartic u^4 + A u^2 + B u + C and its derivatives as polynomialRoots
// sees them ({C, B, A, 0, 1}, then {B, 2A, 0, 4}, {2A, 0, 12}, {0, 24}), with the steps
// of Horner's rule on the two known top coefficients done ahead: for finite x, 0 x + T
// is T and 1 x is x exactly, so these give polynomialRoots's values bit for bit.
struct TorusQuartic {
  double a, b, c;
};
struct TorusCubic {  // 4 u^3 + a2 u + b
  double a2, b;
};
struct TorusQuadratic {  // 12 u^2 + a2
  double a2;
};
void evaluate(const TorusQuartic& p, double x, double& f, double& df) {
  const double f1 = x + 0.0, f2 = f1 * x + p.a, f3 = f2 * x + p.b;
  df = ((x + f1) * x + f2) * x + f3;
  f = f3 * x + p.c;
}
double valueAt(const TorusQuartic& p, double x) {
  return (((x + 0.0) * x + p.a) * x + p.b) * x + p.c;
}
void evaluate(const TorusCubic& p, double x, double& f, double& df) {
  const double f1 = 4.0 * x + 0.0, f2 = f1 * x + p.a2;
  df = (4.0 * x + f1) * x + f2;
  f = f2 * x + p.b;
}
double valueAt(const TorusCubic& p, double x) {
  return ((4.0 * x + 0.0) * x + p.a2) * x + p.b;
}
void evaluate(const TorusQuadratic& p, double x, double& f, double& df) {
  const double f1 = 12.0 * x + 0.0;
  df = 12.0 * x + f1;
  f = f1 * x + p.a2;
}
double valueAt(const TorusQuadratic& p, double x) {
  return (12.0 * x + 0.0) * x + p.a2;
}

// polynomialRoots's loop over the monotone pieces of p between a polynomial's edges,
// run one root at a time so that the torus stops once it has the span it wants: next()
// gives the next root in ascending order, false after the last. The edges come from
// `Edges::next`, which gives the end of each piece in turn, the last being hi.
template <typename Poly, typename Edges>
class PieceRoots {
 public:
  PieceRoots(const Poly& p, Edges& edges, double lo)
      : p_(p), edges_(edges), a_(lo), fa_(valueAt(p, lo)) {}
  bool next(double& root) {
    double b;
    while (edges_.next(b)) {
      const double fb = valueAt(p_, b);
      bool found = false;
      double x = 0.0;
      if ((fa_ < 0.0) != (fb < 0.0)) {
        x = fa_ == 0.0 ? a_ : fb == 0.0 ? b : refineRoot(p_, a_, b, fa_ < 0.0);
        found = !any_ || x > last_;
      }
      a_ = b;
      fa_ = fb;
      if (found) {
        any_ = true;
        last_ = root = x;
        return true;
      }
    }
    return false;
  }

 private:
  const Poly& p_;
  Edges& edges_;
  double a_, fa_;
  bool any_ = false;
  double last_ = 0.0;
};

// Edges from an array: e[0], ..., e[n - 1].
struct ArrayEdges {
  const double* e;
  int n, i = 0;
  bool next(double& b) {
    if (i == n) return false;
    b = e[i++];
    return true;
  }
};

// Edges from the derivative's roots, then hi.
template <typename Roots>
struct RootEdges {
  Roots& roots;
  double hi;
  bool done = false;
  bool next(double& b) {
    if (done) return false;
    if (roots.next(b)) return true;
    done = true;
    b = hi;
    return true;
  }
};

// The roots polynomialRoots({C, B, A, 0, 1}, -h, h, roots) gives for finite h > 0, in
// ascending order, to `take(root)` until it returns true: the same steps on the same
// values (Shapes.TorusSpansAreTheReferencesBitForBit) but for the roots after the
// one taken last, which are never sought, and the quadratic level: it is even and
// [-h, h] symmetric, so every step on its right piece [-0, h] is the negation of that
// on its left [-h, -0] (IEEE rounding is symmetric) and its root is the left one
// negated, not refined again.
template <typename Take>
void torusRoots(double A, double B, double C, double h, Take take) {
  // The linear level: -(1 * 0) / (2 * 12) = -0, inside [-h, h].
  const TorusQuadratic quadratic{2.0 * A};
  double quadraticEdges[3];
  int n = 0;
  const double f0 = valueAt(quadratic, -h), fm = valueAt(quadratic, -0.0);
  if ((f0 < 0.0) != (fm < 0.0)) {
    const double x = f0 == 0.0 ? -h : fm == 0.0 ? -0.0 : refineRoot(quadratic, -h, -0.0, f0 < 0.0);
    quadraticEdges[n++] = x;
    if (-x > x) quadraticEdges[n++] = -x;
  }
  quadraticEdges[n++] = h;
  const TorusCubic cubic{2.0 * A, B};
  const TorusQuartic quartic{A, B, C};
  if (n == 1) {  // the cubic is monotone on [-h, h]: at most one critical point
    double edges[2];
    int k = 0;
    const double fl = valueAt(cubic, -h), fh = valueAt(cubic, h);
    if ((fl < 0.0) != (fh < 0.0))
      edges[k++] = fl == 0.0 ? -h : fh == 0.0 ? h : refineRoot(cubic, -h, h, fl < 0.0);
    edges[k++] = h;
    if (k == 2) {
      const double m = edges[0];
      const double pl = valueAt(quartic, -h), pm = valueAt(quartic, m), ph = valueAt(quartic, h);
      if ((pl < 0.0) != (pm < 0.0) && (pm < 0.0) != (ph < 0.0) && pl != 0.0 && pm != 0.0 &&
          ph != 0.0) {  // a root refined on each side of m, side by side
        Refinement<TorusQuartic> left(-h, m, pl < 0.0), right(m, h, pm < 0.0);
        while (!left.done && !right.done) {
          left.step(quartic);
          right.step(quartic);
        }
        while (!left.done) left.step(quartic);
        while (!right.done) right.step(quartic);
        if (!take(left.x) && right.x > left.x) take(right.x);
        return;
      }
    }
    ArrayEdges quarticEdges{edges, k};
    PieceRoots<TorusQuartic, ArrayEdges> roots(quartic, quarticEdges, -h);
    double x;
    while (roots.next(x))
      if (take(x)) return;
    return;
  }
  ArrayEdges cubicEdges{quadraticEdges, n};
  PieceRoots<TorusCubic, ArrayEdges> critical(cubic, cubicEdges, -h);
  RootEdges<decltype(critical)> quarticEdges{critical, h};
  PieceRoots<TorusQuartic, decltype(quarticEdges)> roots(quartic, quarticEdges, -h);
  double x;
  while (roots.next(x))
    if (take(x)) return;
}

// Inlined and filled field by field (SpanList::append says why).
[[gnu::always_inline]] inline void pushSpan(SpanList& out, const Boundary& in,
                                            const Boundary& out_) {
  if (!(in.t < out_.t)) return;
  Span& s = out.append();
  s.in.t = in.t;
  s.in.normal = in.normal;
  s.in.leaf = in.leaf;
  s.out.t = out_.t;
  s.out.normal = out_.normal;
  s.out.leaf = out_.leaf;
}

// [in, out] = the t-interval where the ray is inside the slab lo <= p[axis] <= hi;
// false when it never is. A ray parallel to the slab gets an unbounded interval.
bool slab(const Ray& ray, int axis, double lo, double hi, int leaf, Boundary& in, Boundary& out) {
  const double o = ray.origin[axis], d = ray.direction[axis];
  Vec3 n(0.0);
  if (d == 0.0) {
    if (o < lo || o > hi) return false;
    in = crossing(-kInf, n, leaf);
    out = crossing(kInf, n, leaf);
    return true;
  }
  double t1 = (lo - o) / d, t2 = (hi - o) / d;
  Vec3 n1(0.0), n2(0.0);
  n1[axis] = -1.0;
  n2[axis] = 1.0;
  if (t1 > t2) {
    std::swap(t1, t2);
    std::swap(n1, n2);
  }
  in = crossing(t1, n1, leaf);
  out = crossing(t2, n2, leaf);
  return true;
}

// Narrows [in, out] to its overlap with [in2, out2]; false when they do not overlap.
bool clip(Boundary& in, Boundary& out, const Boundary& in2, const Boundary& out2) {
  if (in2.t > in.t) in = in2;
  if (out2.t < out.t) out = out2;
  return in.t < out.t;
}

// Roots of a t^2 + 2 b t + c = 0 with a != 0, in ascending order; false if none.
bool quadratic(double a, double b, double c, double& t1, double& t2) {
  const double disc = b * b - a * c;
  if (disc < 0.0) return false;
  const double q = -(b + std::copysign(std::sqrt(disc), b));
  if (q == 0.0) {
    t1 = t2 = 0.0;
    return true;
  }
  t1 = q / a;
  t2 = c / q;
  if (t1 > t2) std::swap(t1, t2);
  return true;
}

// The span [in, out] (normals and leaf too), written in place to the span place()
// returns when in.t < out.t (a span built on the stack from small stores and copied with
// wide loads stalled on store forwarding: SpanList::append); false otherwise.
template <typename Place>
[[gnu::always_inline]] inline bool setSpan(Place place, double tin, const Vec3& nin, double tout,
                                           const Vec3& nout, int leaf) {
  if (!(tin < tout)) return false;
  Span& s = place();
  s.in.t = tin;
  s.in.normal = nin;
  s.in.leaf = leaf;
  s.out.t = tout;
  s.out.normal = nout;
  s.out.leaf = leaf;
  return true;
}

// The one-span shapes (sphere, cube, cylinder, plane) write their span, when there is
// one, where `place` says (setSpan) and say whether there was: intersectUnit appends it
// to its list, firstUnitSpan writes it to its answer. Each inlines the same arithmetic.

// Unit sphere. The quadratic is solved about the point of the line nearest the centre,
// which keeps full precision for rays starting far away.
template <typename Place>
bool sphere(const Ray& ray, int leaf, Place place) {
  const double len = glm::length(ray.direction);
  if (len == 0.0) return false;
  const Vec3 d = ray.direction / len;
  const double t0 = -glm::dot(ray.origin, d);
  const Vec3 nearest = ray.origin + t0 * d;
  const double h2 = 1.0 - glm::dot(nearest, nearest);
  if (h2 <= 0.0) return false;
  const double h = std::sqrt(h2);
  const double ta = (t0 - h) / len, tb = (t0 + h) / len;
  return setSpan(place, ta, ray.origin + ta * ray.direction, tb, ray.origin + tb * ray.direction,
                 leaf);
}

// The three slabs clipped in turn, as slab() and clip() would (ties keep the earlier
// axis), on bare t values: the two crossings are built once, at the end.
template <typename Place>
bool cube(const Ray& ray, int leaf, Place place) {
  double tin = -kInf, tout = kInf;
  int inAxis = -1, outAxis = -1;
  double inSign = 0.0, outSign = 0.0;
  for (int axis = 0; axis < 3; ++axis) {
    const double o = ray.origin[axis], d = ray.direction[axis];
    if (d == 0.0) {
      if (o < -0.5 || o > 0.5) return false;
      continue;
    }
    double t1 = (-0.5 - o) / d, t2 = (0.5 - o) / d;
    double s1 = -1.0, s2 = 1.0;
    if (t1 > t2) {
      std::swap(t1, t2);
      std::swap(s1, s2);
    }
    if (t1 > tin) tin = t1, inAxis = axis, inSign = s1;
    if (t2 < tout) tout = t2, outAxis = axis, outSign = s2;
    if (!(tin < tout)) return false;
  }
  Vec3 nin(0.0), nout(0.0);
  if (inAxis >= 0) nin[inAxis] = inSign;
  if (outAxis >= 0) nout[outAxis] = outSign;
  return setSpan(place, tin, nin, tout, nout, leaf);
}

// The cap slab, then the side's quadratic clipping it, as slab() and clip() would, on
// bare t values: the two crossings are built once, at the end, straight into the list
// (copying Boundary temporaries through slab() and clip() was most of its cost; perf).
template <typename Place>
bool cylinder(const Ray& ray, int leaf, Place place) {
  const Vec3& o = ray.origin;
  const Vec3& d = ray.direction;
  double tin = -kInf, tout = kInf;
  double capIn = 0.0, capOut = 0.0;  // the caps' normals' y (0: no cap, parallel ray)
  if (d.y == 0.0) {
    if (o.y < -0.5 || o.y > 0.5) return false;
  } else {
    tin = (-0.5 - o.y) / d.y;
    tout = (0.5 - o.y) / d.y;
    capIn = -1.0;
    capOut = 1.0;
    if (tin > tout) {
      std::swap(tin, tout);
      std::swap(capIn, capOut);
    }
  }
  const double a = d.x * d.x + d.z * d.z;
  const double c = o.x * o.x + o.z * o.z - 1.0;
  bool sideIn = false, sideOut = false;
  if (a == 0.0) {  // along the axis: the caps bound it
    if (!(c <= 0.0)) return false;
  } else {
    double t1, t2;
    if (!quadratic(a, o.x * d.x + o.z * d.z, c, t1, t2)) return false;
    if (t1 > tin) tin = t1, sideIn = true;
    if (t2 < tout) tout = t2, sideOut = true;
  }
  if (!(tin < tout)) return false;
  auto normal = [&](double t, bool side, double cap) {
    if (!side) return Vec3(0.0, cap, 0.0);
    const Vec3 p = o + t * d;
    return Vec3(p.x, 0.0, p.z);
  };
  return setSpan(place, tin, normal(tin, sideIn, capIn), tout, normal(tout, sideOut, capOut), leaf);
}

// Cone x^2 + z^2 <= (0.5 - y)^2 within the slab -0.5 <= y <= 0.5. The quadric is a
// double cone; the slab keeps only the lower nappe, which is convex.
void cone(const Ray& ray, int leaf, SpanList& out) {
  Boundary in, ex;
  if (!slab(ray, 1, -0.5, 0.5, leaf, in, ex)) return;
  const Vec3& o = ray.origin;
  const Vec3& d = ray.direction;
  const double w0 = 0.5 - o.y;
  const double a = d.x * d.x + d.z * d.z - d.y * d.y;
  const double b = o.x * d.x + o.z * d.z + w0 * d.y;
  const double c = o.x * o.x + o.z * o.z - w0 * w0;
  auto side = [&](double t) {
    if (std::isinf(t)) return crossing(t, Vec3(0.0), leaf);
    const Vec3 p = o + t * d;
    return crossing(t, Vec3(p.x, 0.5 - p.y, p.z), leaf);
  };
  // The quadric's inside as up to two intervals.
  double lo[2], hi[2];
  int pieces = 0;
  const double scale = std::max({d.x * d.x, d.y * d.y, d.z * d.z});
  if (std::abs(a) <= 1e-14 * scale) {  // parallel to a generator: linear
    if (b > 0.0) {
      lo[0] = -kInf, hi[0] = -c / (2.0 * b), pieces = 1;
    } else if (b < 0.0) {
      lo[0] = -c / (2.0 * b), hi[0] = kInf, pieces = 1;
    } else if (c <= 0.0) {
      lo[0] = -kInf, hi[0] = kInf, pieces = 1;
    }
  } else {
    double t1, t2;
    const bool real = quadratic(a, b, c, t1, t2);
    if (a > 0.0) {
      if (real) lo[0] = t1, hi[0] = t2, pieces = 1;
    } else if (!real) {
      lo[0] = -kInf, hi[0] = kInf, pieces = 1;
    } else {
      lo[0] = -kInf, hi[0] = t1, lo[1] = t2, hi[1] = kInf, pieces = 2;
    }
  }
  bool added = false;
  for (int i = 0; i < pieces; ++i) {
    Boundary pin = in, pex = ex;
    if (!clip(pin, pex, side(lo[i]), side(hi[i]))) continue;
    if (added && out.back().out.t >= pin.t) {  // a sliver at the apex: merge
      out.back().out = pex;
    } else {
      out.push_back(Span{pin, pex});
      added = true;
    }
  }
}

// The half-space y <= 0 from the ray's height alone: its origin's and direction's y.
template <typename Place>
bool plane(double o, double d, int leaf, Place place) {
  const Vec3 up(0.0, 1.0, 0.0);
  if (d == 0.0) return o <= 0.0 && setSpan(place, -kInf, up, kInf, up, leaf);
  const double t = -o / d;
  if (d > 0.0) return setSpan(place, -kInf, up, t, up, leaf);
  return setSpan(place, t, up, kInf, up, leaf);
}

// Whether the line q + u d (d unit, q . d = 0 up to rounding; a, b, c the coefficients
// of x^2 + z^2 = c + 2 b u + a u^2) keeps a clearance of kTorusClearance from the torus:
// every point of it above or below the slab |y| <= r + m, or, within that slab, outside
// the cylinder x^2 + z^2 = (1 + r + m)^2 or inside (1 - r - m)^2. Its distance to the
// core circle then exceeds r + m everywhere, so the quartic is at least
// (2 r m + m^2)(1 - r^2) > 1e-7 on the whole line, orders of magnitude above its
// rounding (and the neglected q . d, |d| - 1 terms for |t0| <= 1e4): the solver would
// find no negative value, no root and no span, which torus() returns without solving
// it. Shadow rays crossing the torus's box beside the tube or through its hole end here.
constexpr double kTorusClearance = 1e-3;
bool clearOfTorus(const Vec3& q, const Vec3& d, double t0, double r, double a, double b, double c) {
  if (!(r <= 0.9 && std::abs(t0) <= 1e4)) return false;  // outside the bounds above
  const double top = r + kTorusClearance;
  double u1 = -kInf, u2 = kInf;  // the chord through the slab
  if (d.y == 0.0) {
    if (std::abs(q.y) > top) return true;
  } else {
    u1 = (-top - q.y) / d.y;
    u2 = (top - q.y) / d.y;
    if (u1 > u2) std::swap(u1, u2);
  }
  auto rho2 = [&](double u) { return c + u * (2.0 * b + u * a); };
  // Inside the hole: x^2 + z^2 is convex in u, so its largest value is at an end.
  const double hole = 1.0 - top;
  if (hole > 0.0 && std::isfinite(u1) && std::isfinite(u2) &&
      std::max(rho2(u1), rho2(u2)) < hole * hole)
    return true;
  // Outside: its smallest value is at the vertex, or at the nearer end of the chord.
  const double vertex = a > 0.0 ? std::clamp(-b / a, u1, u2) : 0.0;
  if (!std::isfinite(vertex)) return false;
  const double outer = 1.0 + top;
  return rho2(vertex) > outer * outer;
}

// Torus (|p|^2 + R^2 - r^2)^2 - 4 R^2 (x^2 + z^2) <= 0 with R = 1. The quartic is set up
// in the distance u from the point of the line nearest the centre (unit direction),
// where its coefficients are well conditioned, and solved only on the chord through
// the bounding sphere.
// `span(in, out)` gets each span in turn until it returns true. With `windowed`, a chord
// through the bounding sphere wholly before lo or after hi is not solved: t = (t0 + u)
// / len rounds monotonically in u, and the roots lie in [-h, h], so every span would
// have out.t <= lo or in.t >= hi.
template <typename Take>
void torus(const Ray& ray, double r, int leaf, Take span, bool windowed = false, double lo = -kInf,
           double hi = kInf) {
  const double len = glm::length(ray.direction);
  if (len == 0.0 || r <= 0.0) return;
  const Vec3 d = ray.direction / len;
  const double t0 = -glm::dot(ray.origin, d);
  const Vec3 q = ray.origin + t0 * d;  // q . d = 0
  const double bound = 1.0 + r;
  const double qq = glm::dot(q, q);
  if (qq >= bound * bound) return;
  const double h = std::sqrt(bound * bound - qq) * (1.0 + 1e-6) + 1e-9;
  if (windowed && ((t0 + h) / len <= lo || (t0 - h) / len >= hi)) return;
  const double a = d.x * d.x + d.z * d.z;
  const double b = q.x * d.x + q.z * d.z;
  const double c = q.x * q.x + q.z * q.z;
  if (clearOfTorus(q, d, t0, r, a, b, c)) return;
  const double k = qq + 1.0 - r * r;
  const double coeffs[5] = {k * k - 4.0 * c, -8.0 * b, 2.0 * k - 4.0 * a, 0.0, 1.0};
  auto at = [&](double u) {
    const double t = (t0 + u) / len;
    const Vec3 p = ray.origin + t * ray.direction;
    const double s = glm::dot(p, p) + 1.0 - r * r;
    return crossing(t, 4.0 * s * p - 8.0 * Vec3(p.x, 0.0, p.z), leaf);
  };
  // polynomialRoots's roots paired as they come: a root and the next bound a span when
  // the quartic is negative between them, else the next is tried with the one after.
  bool pending = false;
  double last = 0.0;
  auto take = [&](double root) {
    if (pending && valueAt(std::span<const double>(coeffs), 0.5 * (last + root)) < 0.0) {
      pending = false;
      return span(at(last), at(root));
    }
    pending = true;
    last = root;
    return false;
  };
  if (h < 1e300) return torusRoots(coeffs[2], coeffs[1], coeffs[0], h, take);
  double roots[4];
  const int n = polynomialRoots(coeffs, -h, h, roots);
  for (int i = 0; i < n; ++i)
    if (take(roots[i])) return;
}

}  // namespace

int polynomialRoots(std::span<const double> c, double lo, double hi, double* roots) {
  std::size_t n = c.size();
  while (n > 0 && c[n - 1] == 0.0) --n;
  c = c.first(n);
  if (n < 2 || !(lo <= hi)) return 0;
  if (n == 2) {
    const double x = -c[0] / c[1];
    if (x < lo || x > hi) return 0;
    roots[0] = x;
    return 1;
  }
  // The derivative's roots split [lo, hi] into pieces where the polynomial is monotone.
  double derivative[4];
  for (std::size_t i = 1; i < n; ++i) derivative[i - 1] = static_cast<double>(i) * c[i];
  double edges[6];
  edges[0] = lo;
  const int critical =
      polynomialRoots(std::span<const double>(derivative, n - 1), lo, hi, edges + 1);
  edges[critical + 1] = hi;
  int count = 0;
  double fa = valueAt(c, edges[0]);
  for (int i = 0; i <= critical; ++i) {
    const double a = edges[i], b = edges[i + 1];
    const double fb = valueAt(c, b);
    if ((fa < 0.0) != (fb < 0.0)) {
      double x = fa == 0.0 ? a : fb == 0.0 ? b : refineRoot(c, a, b, fa < 0.0);
      if (count == 0 || x > roots[count - 1]) roots[count++] = x;
    }
    fa = fb;
  }
  return count;
}

Mat4 primitiveMatrix(const Primitive& p) {
  Mat4 m = glm::translate(Mat4(1.0), vec(p.centre));
  m = glm::rotate(m, glm::radians(p.rotation[2]), Vec3(0.0, 0.0, 1.0));
  m = glm::rotate(m, glm::radians(p.rotation[1]), Vec3(0.0, 1.0, 0.0));
  m = glm::rotate(m, glm::radians(p.rotation[0]), Vec3(1.0, 0.0, 0.0));
  return glm::scale(m, vec(p.scale));
}

Aabb unitBounds(Shape kind, double tubeRadius) {
  switch (kind) {
    case Shape::Cube:
      return {Vec3(-0.5), Vec3(0.5)};
    case Shape::Cylinder:
    case Shape::Cone:
      return {Vec3(-1.0, -0.5, -1.0), Vec3(1.0, 0.5, 1.0)};
    case Shape::Plane:
      return {Vec3(-kPlaneExtent), Vec3(kPlaneExtent, 0.0, kPlaneExtent)};
    case Shape::Torus: {
      const double r = std::max(tubeRadius, 0.0);
      return {Vec3(-1.0 - r, -r, -1.0 - r), Vec3(1.0 + r, r, 1.0 + r)};
    }
    case Shape::Sphere:
    case Shape::Ellipsoid:
      break;
  }
  return {Vec3(-1.0), Vec3(1.0)};
}

Aabb transformBounds(const Mat4& m, const Aabb& box) {
  Aabb out{Vec3(kInf), Vec3(-kInf)};
  for (int i = 0; i < 8; ++i) {
    const Vec3 corner((i & 1) ? box.hi.x : box.lo.x, (i & 2) ? box.hi.y : box.lo.y,
                      (i & 4) ? box.hi.z : box.lo.z);
    const Vec3 p = Vec3(m * glm::dvec4(corner, 1.0));
    out.lo = glm::min(out.lo, p);
    out.hi = glm::max(out.hi, p);
  }
  return out;
}

Aabb paddedBox(const Aabb& b, double relative) {
  const double reach = std::max(glm::length(b.lo), glm::length(b.hi));
  const double pad = relative * (1.0 + reach + glm::length(b.hi - b.lo));
  return {b.lo - Vec3(pad), b.hi + Vec3(pad)};
}

void intersectUnit(Shape kind, double tubeRadius, const Ray& ray, int leaf, SpanList& out) {
  auto append = [&]() -> Span& { return out.append(); };
  switch (kind) {
    case Shape::Sphere:
    case Shape::Ellipsoid:
      sphere(ray, leaf, append);
      return;
    case Shape::Cube:
      cube(ray, leaf, append);
      return;
    case Shape::Cylinder:
      cylinder(ray, leaf, append);
      return;
    case Shape::Cone:
      return cone(ray, leaf, out);
    case Shape::Plane:
      plane(ray.origin.y, ray.direction.y, leaf, append);
      return;
    case Shape::Torus:
      return torus(ray, tubeRadius, leaf, [&](const Boundary& in, const Boundary& ex) {
        pushSpan(out, in, ex);
        return false;
      });
  }
}

namespace {

bool inWindow(const Boundary& in, const Boundary& out, double lo, double hi, double minLength) {
  return out.t > lo && in.t < hi && out.t - in.t > minLength;
}

bool inWindow(const Span& s, double lo, double hi, double minLength) {
  return inWindow(s.in, s.out, lo, hi, minLength);
}

}  // namespace

bool firstUnitSpan(Shape kind, double tubeRadius, const Ray& ray, int leaf, double lo, double hi,
                   double minLength, Span& out) {
  auto answer = [&]() -> Span& { return out; };
  switch (kind) {
    case Shape::Sphere:
    case Shape::Ellipsoid:
      return sphere(ray, leaf, answer) && inWindow(out, lo, hi, minLength);
    case Shape::Cube:
      return cube(ray, leaf, answer) && inWindow(out, lo, hi, minLength);
    case Shape::Cylinder:
      return cylinder(ray, leaf, answer) && inWindow(out, lo, hi, minLength);
    case Shape::Plane:
      return firstPlaneSpan(ray.origin.y, ray.direction.y, leaf, lo, hi, minLength, out);
    case Shape::Cone:
    case Shape::Torus:
      break;
  }
  if (kind == Shape::Torus) {  // its spans as they come, until one is in the window
    bool found = false;
    torus(
        ray, tubeRadius, leaf,
        [&](const Boundary& in, const Boundary& ex) {
          if (!inWindow(in, ex, lo, hi, minLength)) return false;
          out.in = in;
          out.out = ex;
          return found = true;
        },
        true, lo, hi);
    return found;
  }
  SpanList spans;  // the cone's up to two spans
  cone(ray, leaf, spans);
  for (const Span& s : spans) {
    if (inWindow(s, lo, hi, minLength)) {
      out = s;
      return true;
    }
  }
  return false;
}

bool firstPlaneSpan(double originY, double directionY, int leaf, double lo, double hi,
                    double minLength, Span& out) {
  return plane(originY, directionY, leaf, [&]() -> Span& { return out; }) &&
         inWindow(out, lo, hi, minLength);
}

}  // namespace ctl::runtime
