#include "compiler/motion/bspline.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace ctl {
namespace {

bool finite(glm::dvec2 p) {
  return std::isfinite(p.x) && std::isfinite(p.y);
}

// Thomas algorithm, for vector or scalar right-hand sides.
template <class V>
std::optional<std::vector<V>> thomas(std::span<const double> sub, std::span<const double> diag,
                                     std::span<const double> super, std::span<const V> rhs) {
  const size_t n = diag.size();
  if (n == 0 || sub.size() != n || super.size() != n || rhs.size() != n) return std::nullopt;
  std::vector<double> c(n, 0.0);  // modified super-diagonal
  std::vector<V> d(n);            // modified right-hand side
  for (size_t i = 0; i < n; ++i) {
    const double m = i == 0 ? diag[0] : diag[i] - sub[i] * c[i - 1];
    if (m == 0.0 || !std::isfinite(m)) return std::nullopt;
    c[i] = i + 1 < n ? super[i] / m : 0.0;
    d[i] = (i == 0 ? rhs[0] : rhs[i] - sub[i] * d[i - 1]) / m;
  }
  for (size_t i = n - 1; i-- > 0;) d[i] -= c[i] * d[i + 1];
  return d;
}

// Cubic B-spline basis weights (order 0..3 derivative) at t, Foley and van Dam's M (§3.2.1).
std::array<double, 4> basis(double t, int order) {
  const double u = 1.0 - t;
  switch (order) {
    case 0:
      return {u * u * u / 6.0, (3 * t * t * t - 6 * t * t + 4) / 6.0,
              (-3 * t * t * t + 3 * t * t + 3 * t + 1) / 6.0, t * t * t / 6.0};
    case 1:
      return {-u * u / 2.0, (3 * t * t - 4 * t) / 2.0, (-3 * t * t + 2 * t + 1) / 2.0, t * t / 2.0};
    case 2:
      return {u, 3 * t - 2, -3 * t + 1, t};
    case 3:
      return {-1, 3, -3, 1};
    default:
      return {0, 0, 0, 0};
  }
}

glm::dvec2 combine(const BSpline& s, size_t segment, double t, int order) {
  const auto idx = segmentVertices(s, segment);
  const auto b = basis(t, order);
  return b[0] * s.vertices[idx[0]] + b[1] * s.vertices[idx[1]] + b[2] * s.vertices[idx[2]] +
         b[3] * s.vertices[idx[3]];
}

}  // namespace

std::optional<std::vector<glm::dvec2>> solveTridiagonal(std::span<const double> sub,
                                                        std::span<const double> diag,
                                                        std::span<const double> super,
                                                        std::span<const glm::dvec2> rhs) {
  return thomas<glm::dvec2>(sub, diag, super, rhs);
}

// Sherman-Morrison (Numerical Recipes' `cyclic`): A = A' + u v^T with the corners folded
// into u = (gamma, 0, .., 0, lower), v = (1, 0, .., 0, upper / gamma).
std::optional<std::vector<glm::dvec2>> solveCyclicTridiagonal(std::span<const double> sub,
                                                              std::span<const double> diag,
                                                              std::span<const double> super,
                                                              double upper, double lower,
                                                              std::span<const glm::dvec2> rhs) {
  const size_t n = diag.size();
  if (n < 3 || diag[0] == 0.0) return std::nullopt;
  const double gamma = -diag[0];
  std::vector<double> bb(diag.begin(), diag.end());
  bb[0] -= gamma;
  bb[n - 1] -= lower * upper / gamma;
  auto x = thomas<glm::dvec2>(sub, bb, super, rhs);
  std::vector<double> u(n, 0.0);
  u[0] = gamma;
  u[n - 1] = lower;
  auto z = thomas<double>(sub, bb, super, u);
  if (!x || !z) return std::nullopt;
  const double vz = (*z)[0] + upper * (*z)[n - 1] / gamma;
  const double denom = 1.0 + vz;  // zero, up to rounding, exactly when A is singular
  if (!std::isfinite(denom) || std::abs(denom) <= 1e-12 * (1.0 + std::abs(vz))) return std::nullopt;
  const glm::dvec2 fact = ((*x)[0] + upper * (*x)[n - 1] / gamma) / denom;
  for (size_t i = 0; i < n; ++i) (*x)[i] -= fact * (*z)[i];
  return x;
}

Outcome<BSpline> interpolateBSpline(std::span<const glm::dvec2> input, bool closed) {
  std::vector<glm::dvec2> p(input.begin(), input.end());
  for (size_t i = 0; i < p.size(); ++i)
    if (!finite(p[i])) return TrackError{"point has a coordinate that is not a finite number", i};
  // A closed curve joins its last point to its first itself (§3.2.2).
  if (closed && p.size() > 1 && p.back() == p.front()) p.pop_back();
  const size_t need = closed ? 3 : 2;
  if (p.size() < need)
    return TrackError{fmt::format("{} B-spline track needs at least {} distinct points, got {}",
                                  closed ? "a closed" : "an open", need, p.size()),
                      std::nullopt};
  for (size_t i = 1; i < p.size(); ++i)
    if (p[i] == p[i - 1])
      return TrackError{
          "point repeats the one before it; a track cannot stand still (use a "
          "hold segment)",
          i};

  BSpline s;
  s.closed = closed;
  s.points = p;
  if (closed) {
    // §3.2.2 closed: cyclic (1 4 1) system, every vertex an unknown.
    const size_t m = p.size();
    std::vector<double> one(m, 1.0), four(m, 4.0);
    std::vector<glm::dvec2> rhs(m);
    for (size_t j = 0; j < m; ++j) rhs[j] = 6.0 * p[j];
    auto v = solveCyclicTridiagonal(one, four, one, 1.0, 1.0, rhs);
    if (!v) return TrackError{"the closed B-spline system is singular", std::nullopt};
    s.vertices = std::move(*v);
    return s;
  }
  // §3.2.2 open: natural ends fix V1 = P0 and V(n+1) = Pn; solve V2..Vn.
  const size_t n = p.size() - 1;
  s.vertices.assign(n + 3, glm::dvec2(0.0));
  s.vertices[1] = p[0];
  s.vertices[n + 1] = p[n];
  if (n >= 2) {
    const size_t k = n - 1;  // unknowns
    std::vector<double> one(k, 1.0), four(k, 4.0);
    std::vector<glm::dvec2> rhs(k);
    for (size_t i = 0; i < k; ++i) rhs[i] = 6.0 * p[i + 1];
    rhs[0] -= p[0];
    rhs[k - 1] -= p[n];
    auto v = solveTridiagonal(one, four, one, rhs);
    if (!v) return TrackError{"the open B-spline system is singular", std::nullopt};
    std::copy(v->begin(), v->end(), s.vertices.begin() + 2);
  }
  s.vertices[0] = 2.0 * p[0] - s.vertices[2];
  s.vertices[n + 2] = 2.0 * p[n] - s.vertices[n];
  return s;
}

size_t segmentCount(const BSpline& s) {
  if (s.closed) return s.vertices.size() >= 3 ? s.vertices.size() : 0;
  return s.vertices.size() >= 4 ? s.vertices.size() - 3 : 0;
}

std::array<size_t, 4> segmentVertices(const BSpline& s, size_t segment) {
  if (!s.closed) return {segment, segment + 1, segment + 2, segment + 3};
  const size_t m = s.vertices.size();
  return {(segment + m - 1) % m, segment % m, (segment + 1) % m, (segment + 2) % m};
}

std::vector<size_t> influencedSegments(const BSpline& s, size_t vertex) {
  std::vector<size_t> out;
  const size_t count = segmentCount(s);
  if (count == 0 || vertex >= s.vertices.size()) return out;
  if (!s.closed) {
    // Open: segment i uses V(i)..V(i+3), so V(j) reaches segments j-3..j.
    for (size_t i = vertex >= 3 ? vertex - 3 : 0; i <= vertex && i < count; ++i) out.push_back(i);
    return out;
  }
  // Closed: segment i uses V(i-1)..V(i+2), so V(j) reaches segments j-2..j+1, cyclically.
  for (size_t k = 0; k < 4; ++k) out.push_back((vertex + count + k - 2) % count);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

glm::dvec2 evaluateSegment(const BSpline& s, size_t segment, double t) {
  return combine(s, segment, t, 0);
}

glm::dvec2 segmentDerivative(const BSpline& s, size_t segment, double t, int order) {
  return combine(s, segment, t, order);
}

Outcome<BSpline> moveVertex(BSpline s, size_t vertex, glm::dvec2 position) {
  if (vertex >= s.vertices.size())
    return TrackError{fmt::format("no such control vertex; this B-spline has {} (numbered from 0)",
                                  s.vertices.size()),
                      vertex};
  if (!finite(position))
    return TrackError{"control vertex position is not a finite number", vertex};
  s.vertices[vertex] = position;  // §3.2.3: only its segments change
  return s;
}

std::vector<glm::dvec2> segmentPoints(const BSpline& s, size_t segment, int resolution) {
  std::vector<glm::dvec2> out;
  const size_t count = segmentCount(s);
  if (segment >= count || resolution < 1) return out;
  out.reserve(static_cast<size_t>(resolution) + 1);
  for (int k = 0; k < resolution; ++k)
    out.push_back(evaluateSegment(s, segment, double(k) / resolution));
  // The joint belongs to the next segment, so neighbours agree on it bit for bit.
  if (segment + 1 < count)
    out.push_back(evaluateSegment(s, segment + 1, 0.0));
  else
    out.push_back(s.closed ? evaluateSegment(s, 0, 0.0) : evaluateSegment(s, segment, 1.0));
  return out;
}

std::vector<glm::dvec2> evaluateBSpline(const BSpline& s, int resolution) {
  std::vector<glm::dvec2> out;
  const size_t count = segmentCount(s);
  if (count == 0 || resolution < 1) return out;
  out.reserve(count * resolution + 1);
  for (size_t i = 0; i < count; ++i) {
    auto seg = segmentPoints(s, i, resolution);
    out.insert(out.end(), seg.begin(), seg.end() - 1);
  }
  out.push_back(segmentPoints(s, count - 1, resolution).back());
  return out;
}

bool reevaluateSegments(const BSpline& s, int resolution, std::span<const size_t> segments,
                        std::vector<glm::dvec2>& polyline) {
  const size_t count = segmentCount(s);
  if (count == 0 || resolution < 1 || polyline.size() != count * resolution + 1) return false;
  for (size_t seg : segments)
    if (seg >= count) return false;
  for (size_t seg : segments) {
    auto pts = segmentPoints(s, seg, resolution);
    std::copy(pts.begin(), pts.end(), polyline.begin() + seg * resolution);
  }
  if (s.closed) polyline.back() = polyline.front();
  return true;
}

}  // namespace ctl
