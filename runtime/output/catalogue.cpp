#include "runtime/output/catalogue.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "runtime/trace/camera.h"
#include "runtime/trace/csg.h"
#include "runtime/trace/scene_from_table.h"
#include "runtime/trace/tracer.h"

namespace ctl::runtime {
namespace {

// Beyond this a box is a plane's (kPlaneExtent), not a model's.
constexpr double kUnbounded = 1.0e4;

// The box holding every box; the unit box about the origin when there are none.
Aabb unionOf(const std::vector<Aabb>& boxes) {
  Aabb all = boxes.empty() ? Aabb{Vec3(-1.0), Vec3(1.0)} : boxes.front();
  for (const Aabb& b : boxes) {
    all.lo = glm::min(all.lo, b.lo);
    all.hi = glm::max(all.hi, b.hi);
  }
  return all;
}

// The boxes of a solid's pieces: a union is its two sides (the rocks of a landscape, wide
// apart), anything else one box.
void collectPieces(const CsgTree& tree, int node, const std::vector<Aabb>& primitiveBoxes,
                   std::vector<Aabb>& out) {
  const CsgNode& n = tree.nodes[size_t(node)];
  if (n.op == CsgOp::Union) {
    collectPieces(tree, n.left, primitiveBoxes, out);
    collectPieces(tree, n.right, primitiveBoxes, out);
    return;
  }
  CsgTree piece = tree;
  piece.root = node;
  bool empty = false;
  const Aabb box = csgBounds(piece, primitiveBoxes, empty);
  if (!empty) out.push_back(box);
}

std::vector<Aabb> pieceBounds(const CsgTree& tree, const std::vector<Aabb>& primitiveBoxes) {
  std::vector<Aabb> out;
  if (validCsgTree(tree, int(primitiveBoxes.size())))
    collectPieces(tree, tree.root, primitiveBoxes, out);
  return out;
}

// Adds a camera (and, when it has none, two lights) to the entry's table, all at frame 1.
table::Table withViewer(const table::Table& entry, const Camera& camera, const Aabb& box) {
  table::Table t = entry;
  auto add = [&t](table::ObjectKind kind, const std::string& name) {
    table::ObjectInfo info;
    info.code = int(t.objects.size()) + 1;
    info.kind = kind;
    info.name = name;
    info.model = "-";
    t.objects.push_back(info);
    table::Row row;
    row.frame = 1;
    row.object = info.code;
    t.rows.push_back(row);
    return info.code;
  };
  const bool lit = std::any_of(t.objects.begin(), t.objects.end(), [](const table::ObjectInfo& o) {
    return o.kind == table::ObjectKind::Light;
  });
  add(table::ObjectKind::Camera, "catalogue_camera");
  table::Row& view = t.rows.back();
  view.position = {camera.position.x, camera.position.y, camera.position.z};
  view.heading = camera.heading;
  view.zoom = camera.lensAngle;
  if (!lit) {
    // Key light up and to the left of the camera, fill from behind it (three-point
    // lighting without the back light).
    const Vec3 forward = viewDirection(camera.heading, 0.0);
    const Vec3 right(forward.z, 0.0, -forward.x);
    const double reach =
        glm::length(box.hi - box.lo) + glm::distance(camera.position, (box.lo + box.hi) * 0.5);
    const Vec3 key = camera.position - right * (0.5 * reach) + Vec3(0.0, 0.7 * reach, 0.0);
    const int keyCode = add(table::ObjectKind::Light, "catalogue_key");
    t.rows.back().position = {key.x, key.y, key.z};
    t.rows.back().intensity = 0.85;
    t.models.lights.push_back({keyCode, table::LightType::Point});
    const int fillCode = add(table::ObjectKind::Light, "catalogue_fill");
    t.rows.back().intensity = 0.35;
    const Vec3 fill = forward + right * 0.4 - Vec3(0.0, 0.3, 0.0);
    table::LightInfo info{fillCode, table::LightType::Infinite};
    info.direction = {fill.x, fill.y, fill.z};
    t.models.lights.push_back(info);
  }
  return t;
}

}  // namespace

std::vector<Aabb> framingBoxes(const Scene& scene) {
  std::vector<Aabb> solid, flat;
  for (const Instance& inst : scene.instances) {
    if (inst.model < 0 || inst.model >= int(scene.models.size())) continue;
    const Model& model = scene.models[size_t(inst.model)];
    std::vector<Aabb> primitiveBoxes;
    for (const Primitive& p : model.primitives)
      primitiveBoxes.push_back(transformBounds(primitiveMatrix(p), unitBounds(p.shape, p.tube)));
    for (const Solid& s : model.solids)
      for (const Aabb& local : pieceBounds(s.tree, primitiveBoxes)) {
        const Vec3 size = local.hi - local.lo;
        if (std::max({size.x, size.y, size.z}) > kUnbounded) continue;
        const Aabb box = transformBounds(inst.transform, local);
        const Vec3 extent = box.hi - box.lo;
        (extent.y * 20.0 < std::max(extent.x, extent.z) ? flat : solid).push_back(box);
      }
  }
  if (!solid.empty()) return solid;
  if (!flat.empty()) return flat;
  return {{Vec3(-1.0), Vec3(1.0)}};
}

Camera frontElevation(const std::vector<Aabb>& boxes, Elevation elevation, double aspect,
                      double lens, double fill) {
  const Aabb all = unionOf(boxes);
  const Vec3 centre = (all.lo + all.hi) * 0.5;
  const double tanH = std::tan(glm::radians(lens) / 2) * fill, tanV = tanH / aspect;
  // Looking along +z (a set) the camera stands at z0 with, for every corner, |dx| <= (z -
  // z0) tanH and |dy| <= (z - z0) tanV; looking along -z (a cast member) the same with
  // z0 - z. `depth` is how far in front of the camera each corner is.
  const double toward = elevation == Elevation::set ? 1.0 : -1.0;
  const double minimum = 1e-3 * std::max(1.0, glm::length(all.hi - all.lo));
  double reach = -std::numeric_limits<double>::infinity();
  for (const Aabb& b : boxes)
    for (int i = 0; i < 8; ++i) {
      const Vec3 corner{i & 1 ? b.hi.x : b.lo.x, i & 2 ? b.hi.y : b.lo.y, i & 4 ? b.hi.z : b.lo.z};
      const double depth = std::max(
          {std::abs(corner.x - centre.x) / tanH, std::abs(corner.y - centre.y) / tanV, minimum});
      // The camera's z must be at most (set) or at least (cast) this.
      reach = std::max(reach, -toward * corner.z + depth);
    }
  Camera c;
  c.lensAngle = lens;
  c.aspect = aspect;
  c.position = {centre.x, centre.y, -toward * reach};
  c.heading = elevation == Elevation::set ? 0.0 : 180.0;
  return c;
}

Image renderElevation(const table::Table& entry, Elevation elevation,
                      const CatalogueSettings& settings) {
  const int width = std::max(settings.width, 1), height = std::max(1, settings.width * 3 / 4);
  const double aspect = double(width) / height;
  // First with a camera anywhere, for the placed models' bounds; then with the framing one.
  std::vector<Aabb> boxes;
  {
    const table::Table probe = withViewer(entry, Camera{}, unionOf({}));
    const TableScenes scenes = prepareScenes(probe);
    boxes = framingBoxes(sceneAt(scenes, 1));
  }
  const Camera camera = frontElevation(boxes, elevation, aspect, settings.lens, settings.fill);
  table::Table t = withViewer(entry, camera, unionOf(boxes));
  t.fieldW = width;
  t.fieldH = height;
  if (t.models.stage.models.empty())
    t.models.stage.background = {settings.castBackground.r, settings.castBackground.g,
                                 settings.castBackground.b};
  const TableScenes scenes = prepareScenes(t);
  Scene scene = sceneAt(scenes, 1);
  RenderSettings rs;
  rs.width = width;
  rs.height = height;
  rs.samplesPerAxis = std::max(settings.samplesPerAxis, 1);
  return render(scene, rs);
}

Image catalogueSheet(const std::vector<CatalogueCell>& cells, const CatalogueSettings& settings,
                     SheetLayout* layout) {
  std::vector<SheetFrame> frames;
  for (size_t i = 0; i < cells.size(); ++i) {
    SheetFrame f;
    f.frame = int(i) + 1;
    f.image = cells[i].image;
    f.label = cells[i].label;
    frames.push_back(std::move(f));
  }
  SheetSettings s;
  s.columns = settings.columns;
  s.title = settings.title;
  return contactSheet(frames, s, layout);
}

}  // namespace ctl::runtime
