// Triangle meshes of the models (docs/export.md) for the formats that carry surfaces, not
// solids (glTF, USD): each primitive tessellated in its unit space (scene.h) and placed by
// its model-from-unit matrix; each CSG solid resolved to one closed mesh by CGAL's
// corefinement Booleans (solid_mesh.h). Triangles wind counter-clockwise seen from
// outside, by the component cross product: (b − a) × (c − a) points out.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "runtime/trace/scene.h"

namespace ctl::runtime {

struct Mesh {
  std::vector<Vec3> points;
  std::vector<std::array<std::uint32_t, 3>> triangles;
};

// How finely round primitives are cut: segments around, and rings from pole to pole.
struct Tessellation {
  int segments = 32;
  int rings = 16;
};

// A plane (the half-space y <= 0) as a mesh: a slab this far out in unit space each way
// and this deep, closed so that it can take part in CSG.
inline constexpr double kPlaneMeshExtent = 100.0;

// The unit primitive, closed and outward-facing.
Mesh unitMesh(Shape kind, double tubeRadius, const Tessellation& t = {});

// A primitive in its model's space.
Mesh primitiveMesh(const Primitive& p, const Tessellation& t = {});

// Every point moved by `m`; a mirroring `m` has its triangles turned back outward.
Mesh transformed(Mesh mesh, const Mat4& m);

}  // namespace ctl::runtime
