// Analytic ray–primitive intersection in each primitive's unit space (sizes in
// scene.h), producing span lists, plus the transforms that place a primitive.
#pragma once

#include <span>

#include "runtime/trace/scene.h"
#include "runtime/trace/spans.h"

namespace ctl::runtime {

struct Aabb {
  Vec3 lo{0.0};
  Vec3 hi{0.0};
};

// Planes are unbounded; their boxes (and so Embree's) stop this far out, in unit space.
inline constexpr double kPlaneExtent = 1.0e6;

// How much the tracer pads the world boxes of primitives and parts (paddedBox).
inline constexpr double kWorldBoxPad = 1e-6;

// Model-from-unit matrix of a primitive (order in scene.h).
Mat4 primitiveMatrix(const Primitive& p);

// The bounds of a unit primitive in its unit space.
Aabb unitBounds(Shape kind, double tubeRadius);

// The box holding `box` after `m` is applied to it (all eight corners).
Aabb transformBounds(const Mat4& m, const Aabb& box);

// `box` grown on every side by `relative` × (1 + its distance from the origin + its
// diagonal): room for the rounding of the t values of box tests along world rays.
Aabb paddedBox(const Aabb& box, double relative);

// Appends to `out` the spans of `ray` (in unit space) inside the unit primitive, sorted
// and disjoint, over the whole line (t may be negative). Every boundary gets `leaf`.
void intersectUnit(Shape kind, double tubeRadius, const Ray& ray, int leaf, SpanList& out);

// The first span intersectUnit gives that overlaps the window (out.t > lo, in.t < hi) and
// is longer than minLength, in `out`; false when there is none. The same bits as the
// list filtered, without a list for the shapes of one span (sphere, ellipsoid, cube,
// cylinder, plane): the tracer's path for a part that is one primitive (issue 11).
bool firstUnitSpan(Shape kind, double tubeRadius, const Ray& ray, int leaf, double lo, double hi,
                   double minLength, Span& out);

// The same for the plane (the half-space y <= 0), from the ray's height alone: the y of
// its origin and of its direction in unit space.
bool firstPlaneSpan(double originY, double directionY, int leaf, double lo, double hi,
                    double minLength, Span& out);

// The real roots, in ascending order, of the polynomial sum c[i] x^i (degree =
// c.size() - 1, at most 4) that lie in [lo, hi] and where it changes sign (a double
// root that only touches zero is not reported). Robust: each root is isolated between
// the roots of the derivative, where the polynomial is monotone, then refined by
// safeguarded Newton iteration to full double precision. Returns the count written.
int polynomialRoots(std::span<const double> c, double lo, double hi, double* roots);

}  // namespace ctl::runtime
