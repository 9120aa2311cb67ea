#include "compiler/collisions.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

namespace ctl {
namespace {

// A unit primitive's farthest point from its centre, at scale 1.
double unitRadius(const decl::Primitive& p) {
  switch (p.kind) {
    case decl::PrimitiveKind::Sphere:
    case decl::PrimitiveKind::Ellipsoid:
      return 1.0;
    case decl::PrimitiveKind::Cube:
      return std::sqrt(3.0) / 2.0;
    case decl::PrimitiveKind::Cylinder:
    case decl::PrimitiveKind::Cone:
      return std::sqrt(1.25);
    case decl::PrimitiveKind::Torus:
      return 1.0 + p.minorRadius;
    case decl::PrimitiveKind::Plane:
      return 0.0;
  }
  return 1.0;
}

}  // namespace

double modelRadius(const decl::Model& m) {
  double r = 0;
  for (const auto& p : m.primitives) {
    if (p.kind == decl::PrimitiveKind::Plane) continue;
    double s = std::max({std::fabs(p.scale[0]), std::fabs(p.scale[1]), std::fabs(p.scale[2])});
    double c = std::sqrt(p.center[0] * p.center[0] + p.center[1] * p.center[1] +
                         p.center[2] * p.center[2]);
    r = std::max(r, c + s * unitRadius(p));
  }
  return r;
}

std::vector<Overlap> overlaps(const std::vector<std::vector<Body>>& bodies, int firstFrame) {
  std::vector<Overlap> out;
  for (size_t a = 0; a < bodies.size(); ++a)
    for (size_t b = a + 1; b < bodies.size(); ++b) {
      size_t n = std::min(bodies[a].size(), bodies[b].size());
      int start = -1;
      for (size_t i = 0; i <= n; ++i) {
        bool hit = false;
        if (i < n) {
          const Body& p = bodies[a][i];
          const Body& q = bodies[b][i];
          hit = p.present && q.present && p.radius > 0 && q.radius > 0 &&
                glm::length(p.centre - q.centre) < p.radius + q.radius;
        }
        if (hit && start < 0) start = int(i);
        if (!hit && start >= 0) {
          out.push_back({a, b, firstFrame + start, firstFrame + int(i) - 1});
          start = -1;
        }
      }
    }
  return out;
}

}  // namespace ctl
