#include "compiler/plan/collisions.h"

#include <algorithm>
#include <cmath>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <limits>

namespace ctl {
namespace {

// A unit primitive's farthest point from its centre, at scale 1.
double unitRadius(const decl::Primitive& p) {
  switch (p.shape) {
    case decl::Shape::Sphere:
    case decl::Shape::Ellipsoid:
      return 1.0;
    case decl::Shape::Cube:
      return std::sqrt(3.0) / 2.0;
    case decl::Shape::Cylinder:
    case decl::Shape::Cone:
      return std::sqrt(1.25);
    case decl::Shape::Torus:
      return 1.0 + p.tube;
    case decl::Shape::Plane:
      return 0.0;
  }
  return 1.0;
}

}  // namespace

ModelBound modelBound(const decl::Model& m) {
  struct Ball {
    glm::dvec3 centre;
    double radius;
  };
  std::vector<Ball> balls;
  for (const auto& p : m.primitives) {
    if (p.shape == decl::Shape::Plane) continue;
    double s = std::max({std::fabs(p.scale[0]), std::fabs(p.scale[1]), std::fabs(p.scale[2])});
    balls.push_back({{p.centre[0], p.centre[1], p.centre[2]}, s * unitRadius(p)});
  }
  ModelBound out;
  if (balls.empty()) return out;
  glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-lo);
  for (const auto& b : balls) {
    lo = glm::min(lo, b.centre - b.radius);
    hi = glm::max(hi, b.centre + b.radius);
  }
  out.centre = (lo + hi) / 2.0;
  for (const auto& b : balls)
    out.radius = std::max(out.radius, glm::length(b.centre - out.centre) + b.radius);
  return out;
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
