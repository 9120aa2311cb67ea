#include "runtime/export/mesh.h"

#include <cmath>
#include <numbers>

#include "runtime/trace/shapes.h"

namespace ctl::runtime {
namespace {

using Index = std::uint32_t;

Index add(Mesh& m, Vec3 p) {
  m.points.push_back(p);
  return Index(m.points.size() - 1);
}

// A point just inside the unit primitive near the triangle: the triangle faces away from it.
Vec3 insideNear(Shape kind, const Vec3& c) {
  if (kind == Shape::Torus) {
    const double r = std::hypot(c.x, c.z);
    return r > 1e-12 ? Vec3(c.x / r, 0.0, c.z / r) : Vec3(1.0, 0.0, 0.0);
  }
  if (kind == Shape::Plane) return Vec3(0.0, -0.5 * kPlaneMeshExtent, 0.0);
  return Vec3(0.0);
}

// Every triangle turned to face away from the inside (the shapes are convex, or a torus
// whose tube is convex about its ring).
void orientOutward(Mesh& m, Shape kind) {
  for (auto& t : m.triangles) {
    const Vec3 a = m.points[t[0]], b = m.points[t[1]], c = m.points[t[2]];
    const Vec3 n = glm::cross(b - a, c - a);
    if (glm::dot(n, (a + b + c) / 3.0 - insideNear(kind, (a + b + c) / 3.0)) < 0.0)
      std::swap(t[1], t[2]);
  }
}

void quad(Mesh& m, Index a, Index b, Index c, Index d) {
  m.triangles.push_back({a, b, c});
  m.triangles.push_back({a, c, d});
}

Mesh box(const Vec3& lo, const Vec3& hi) {
  Mesh m;
  for (int i = 0; i < 8; ++i)
    add(m, Vec3(i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z));
  quad(m, 0, 1, 3, 2);  // z = lo
  quad(m, 4, 5, 7, 6);  // z = hi
  quad(m, 0, 1, 5, 4);  // y = lo
  quad(m, 2, 3, 7, 6);  // y = hi
  quad(m, 0, 2, 6, 4);  // x = lo
  quad(m, 1, 3, 7, 5);  // x = hi
  return m;
}

// A solid of revolution about y: rings of (radius, y) from the bottom up; a ring of radius
// 0 is one point (a pole or an apex); the first and last rings are closed by caps.
Mesh lathe(const std::vector<std::array<double, 2>>& profile, int segments) {
  Mesh m;
  std::vector<std::vector<Index>> rings;
  for (const auto& [r, y] : profile) {
    std::vector<Index> ring;
    if (r <= 0.0) {
      ring.push_back(add(m, Vec3(0.0, y, 0.0)));
    } else {
      for (int s = 0; s < segments; ++s) {
        const double a = 2.0 * std::numbers::pi * s / segments;
        ring.push_back(add(m, Vec3(r * std::cos(a), y, r * std::sin(a))));
      }
    }
    rings.push_back(std::move(ring));
  }
  auto at = [&](const std::vector<Index>& ring, int s) {
    return ring.size() == 1 ? ring[0] : ring[size_t(s % segments)];
  };
  for (size_t k = 0; k + 1 < rings.size(); ++k)
    for (int s = 0; s < segments; ++s) {
      const Index a = at(rings[k], s), b = at(rings[k], s + 1), c = at(rings[k + 1], s + 1),
                  d = at(rings[k + 1], s);
      if (a != b) m.triangles.push_back({a, b, c});
      if (c != d) m.triangles.push_back({a, c, d});
    }
  for (size_t k : {size_t(0), rings.size() - 1}) {
    if (rings[k].size() == 1) continue;
    const Index centre = add(m, Vec3(0.0, profile[k][1], 0.0));
    for (int s = 0; s < segments; ++s)
      m.triangles.push_back({centre, at(rings[k], s), at(rings[k], s + 1)});
  }
  return m;
}

}  // namespace

Mesh unitMesh(Shape kind, double tubeRadius, const Tessellation& t) {
  const int n = std::max(t.segments, 3), rings = std::max(t.rings, 2);
  Mesh m;
  switch (kind) {
    case Shape::Cube:
      m = box(Vec3(-0.5), Vec3(0.5));
      break;
    case Shape::Plane:
      m = box(Vec3(-kPlaneMeshExtent, -kPlaneMeshExtent, -kPlaneMeshExtent),
              Vec3(kPlaneMeshExtent, 0.0, kPlaneMeshExtent));
      break;
    case Shape::Cylinder:
      m = lathe({{1.0, -0.5}, {1.0, 0.5}}, n);
      break;
    case Shape::Cone:
      m = lathe({{1.0, -0.5}, {0.0, 0.5}}, n);
      break;
    case Shape::Sphere:
    case Shape::Ellipsoid: {
      std::vector<std::array<double, 2>> profile;
      for (int k = 0; k <= rings; ++k) {
        const double a = std::numbers::pi * k / rings;  // from the bottom pole
        profile.push_back({k == 0 || k == rings ? 0.0 : std::sin(a), -std::cos(a)});
      }
      m = lathe(profile, n);
      break;
    }
    case Shape::Torus: {
      const int around = std::max(t.rings, 3);
      std::vector<Index> grid;
      for (int s = 0; s < n; ++s)
        for (int k = 0; k < around; ++k) {
          const double a = 2.0 * std::numbers::pi * s / n, b = 2.0 * std::numbers::pi * k / around;
          const double r = 1.0 + tubeRadius * std::cos(b);
          grid.push_back(add(m, Vec3(r * std::cos(a), tubeRadius * std::sin(b), r * std::sin(a))));
        }
      auto at = [&](int s, int k) { return grid[size_t((s % n) * around + k % around)]; };
      for (int s = 0; s < n; ++s)
        for (int k = 0; k < around; ++k)
          quad(m, at(s, k), at(s + 1, k), at(s + 1, k + 1), at(s, k + 1));
      break;
    }
  }
  orientOutward(m, kind);
  return m;
}

Mesh transformed(Mesh mesh, const Mat4& m) {
  for (Vec3& p : mesh.points) p = Vec3(m * glm::dvec4(p, 1.0));
  if (glm::determinant(glm::dmat3(m)) < 0.0)
    for (auto& t : mesh.triangles) std::swap(t[1], t[2]);
  return mesh;
}

Mesh primitiveMesh(const Primitive& p, const Tessellation& t) {
  return transformed(unitMesh(p.shape, p.tube, t), primitiveMatrix(p));
}

}  // namespace ctl::runtime
