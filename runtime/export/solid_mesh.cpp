#include "runtime/export/solid_mesh.h"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Surface_mesh.h>
#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>
#include <tuple>

namespace ctl::runtime {
namespace {

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using Surface = CGAL::Surface_mesh<Kernel::Point_3>;
namespace PMP = CGAL::Polygon_mesh_processing;

Surface surfaceOf(const Mesh& m) {
  Surface s;
  std::vector<Surface::Vertex_index> v;
  for (const Vec3& p : m.points) v.push_back(s.add_vertex(Kernel::Point_3(p.x, p.y, p.z)));
  for (const auto& t : m.triangles) s.add_face(v[t[0]], v[t[1]], v[t[2]]);
  return s;
}

// CGAL's output order depends on what it resolved before in the same process (its box
// intersection numbers its boxes globally): points sorted by coordinates, each triangle
// starting at its least index, triangles sorted, so the same solid is the same bytes.
Mesh canonical(Mesh m) {
  std::vector<std::uint32_t> order(m.points.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = std::uint32_t(i);
  auto less = [&](std::uint32_t a, std::uint32_t b) {
    const Vec3 &p = m.points[a], &q = m.points[b];
    return std::tie(p.x, p.y, p.z) < std::tie(q.x, q.y, q.z);
  };
  std::stable_sort(order.begin(), order.end(), less);
  std::vector<std::uint32_t> to(order.size());
  Mesh out;
  for (size_t i = 0; i < order.size(); ++i) {
    to[order[i]] = std::uint32_t(i);
    out.points.push_back(m.points[order[i]]);
  }
  for (auto t : m.triangles) {
    for (auto& v : t) v = to[v];
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    out.triangles.push_back(t);
  }
  std::sort(out.triangles.begin(), out.triangles.end());
  return out;
}

Mesh meshOf(Surface& s) {
  PMP::triangulate_faces(s);
  Mesh m;
  std::map<Surface::Vertex_index, std::uint32_t> index;
  for (auto v : s.vertices()) {
    const auto& p = s.point(v);
    index[v] = std::uint32_t(m.points.size());
    m.points.emplace_back(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  }
  for (auto f : s.faces()) {
    std::array<std::uint32_t, 3> t{};
    int i = 0;
    for (auto v : CGAL::vertices_around_face(s.halfedge(f), s)) t[size_t(i++ % 3)] = index[v];
    m.triangles.push_back(t);
  }
  return canonical(std::move(m));
}

Surface resolve(const Model& model, const CsgTree& tree, int node, const std::string& where,
                const Tessellation& t) {
  const CsgNode& n = tree.nodes.at(size_t(node));
  if (n.op == CsgOp::Leaf)
    return surfaceOf(primitiveMesh(model.primitives.at(size_t(n.primitive)), t));
  Surface a = resolve(model, tree, n.left, where, t);
  Surface b = resolve(model, tree, n.right, where, t);
  Surface out;
  bool ok = false;
  if (n.op == CsgOp::Union) ok = PMP::corefine_and_compute_union(a, b, out);
  if (n.op == CsgOp::Intersection) ok = PMP::corefine_and_compute_intersection(a, b, out);
  if (n.op == CsgOp::Difference) ok = PMP::corefine_and_compute_difference(a, b, out);
  if (!ok)
    throw std::runtime_error(
        fmt::format("{}: CGAL cannot resolve the CSG solid to a closed mesh", where));
  return out;
}

}  // namespace

Mesh solidMesh(const Model& model, const Solid& solid, const std::string& where,
               const Tessellation& t) {
  const CsgNode& root = solid.tree.nodes.at(size_t(solid.tree.root));
  if (root.op == CsgOp::Leaf) return primitiveMesh(model.primitives.at(size_t(root.primitive)), t);
  Surface s = resolve(model, solid.tree, solid.tree.root, where, t);
  return meshOf(s);
}

}  // namespace ctl::runtime
