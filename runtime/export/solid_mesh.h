// A CSG solid (scene.h's CsgTree) as one closed triangle mesh in its model's space, by
// CGAL's corefinement Booleans (Polygon_mesh_processing::corefine_and_compute_union,
// …_intersection, …_difference) on the tessellated primitives, with exact constructions
// so that coplanar faces (a cap flush with a box's side) resolve. docs/export.md says why
// CGAL rather than OpenVDB.
#pragma once

#include <string>

#include "runtime/export/mesh.h"

namespace ctl::runtime {

// Throws std::runtime_error naming `where` when CGAL cannot resolve the solid (a
// primitive whose mesh is not a closed surface, say a zero scale).
Mesh solidMesh(const Model& model, const Solid& solid, const std::string& where,
               const Tessellation& t = {});

}  // namespace ctl::runtime
