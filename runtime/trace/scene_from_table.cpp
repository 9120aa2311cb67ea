#include "runtime/trace/scene_from_table.h"

#include <fmt/format.h>

#include <algorithm>
#include <glm/gtc/matrix_transform.hpp>
#include <stdexcept>

#include "runtime/trace/camera.h"
#include "runtime/trace/csg.h"
#include "runtime/trace/frame_transform.h"

namespace ctl::runtime {
namespace {

Material materialOf(const table::Material& m) {
  Material out;
  static_cast<table::Material&>(out) = m;  // the tracer's own shading terms keep defaults
  return out;
}

Model modelOf(const table::Model& m, const std::map<std::string, Material>& materials) {
  Model out;
  out.name = m.name;
  out.primitives = m.primitives;
  for (size_t d = 0; d < m.displays.size(); ++d) {
    const table::Display& display = m.displays[d];
    const std::string where = fmt::format("model '{}', display {}", m.name, d + 1);
    auto mat = materials.find(display.material);
    if (mat == materials.end())
      throw std::runtime_error(fmt::format("{}: no material '{}'", where, display.material));
    Solid s;
    s.material = mat->second;
    s.tree = display.shape;  // the table's tree, evaluated as it is
    std::string why;
    if (!validCsgTree(s.tree, int(out.primitives.size()), &why))
      throw std::runtime_error(fmt::format("{}: {}", where, why));
    out.solids.push_back(std::move(s));
  }
  return out;
}

// The materials a cast member's solids are drawn with at this frame: its scheme, then the
// row's colour overrides (by the model's material name or the scheme's).
std::vector<MaterialOverride> overridesFor(const TableScenes& sc, const Model& model,
                                           const table::CastInfo* cast, const table::Row& row) {
  std::vector<MaterialOverride> out;
  if (!cast && row.colours.empty()) return out;
  std::vector<std::string> seen;
  for (const Solid& solid : model.solids) {
    const std::string& name = solid.material.name;
    if (std::find(seen.begin(), seen.end(), name) != seen.end()) continue;
    seen.push_back(name);
    Material m = solid.material;
    bool changed = false;
    if (cast)
      for (const auto& e : cast->scheme)
        if (e.from == name) {
          auto it = sc.materials.find(e.to);
          if (it == sc.materials.end())
            throw std::runtime_error(
                fmt::format("scheme names material '{}', which the table does not list", e.to));
          m = it->second;
          changed = true;
          break;
        }
    for (const auto& c : row.colours)
      if (c.material == name || c.material == m.name) {
        m.colour = c.rgb;
        changed = true;
      }
    if (changed) out.push_back({name, std::move(m)});
  }
  return out;
}

}  // namespace

TableScenes prepareScenes(const table::Table& t) {
  TableScenes sc;
  sc.table = &t;
  if (t.fieldH > 0 && t.fieldW > 0) sc.aspect = double(t.fieldW) / t.fieldH;
  for (const auto& m : t.models.materials) sc.materials[m.name] = materialOf(m);
  for (const auto& m : t.models.models) {
    sc.modelIndex[m.name] = int(sc.models.size());
    sc.models.push_back(modelOf(m, sc.materials));
  }
  for (const auto& p : t.models.stage.models) {
    auto it = sc.modelIndex.find(p.model);
    if (it == sc.modelIndex.end())
      throw std::runtime_error(
          fmt::format("the set places model '{}', which the table does not list", p.model));
    Instance inst;
    inst.model = it->second;
    inst.transform = glm::translate(Mat4(1.0), vec(p.at));
    sc.staticInstances.push_back(std::move(inst));
  }
  sc.lights.assign(t.objects.size(), nullptr);
  sc.cast.assign(t.objects.size(), nullptr);
  for (const auto& l : t.models.lights)
    if (l.object >= 1 && l.object <= int(t.objects.size())) sc.lights[size_t(l.object - 1)] = &l;
  for (const auto& c : t.models.cast)
    if (c.object >= 1 && c.object <= int(t.objects.size())) sc.cast[size_t(c.object - 1)] = &c;
  return sc;
}

std::span<const table::Row> rowsAt(const table::Table& t, int frame) {
  auto lo = std::lower_bound(t.rows.begin(), t.rows.end(), frame,
                             [](const table::Row& r, int f) { return r.frame < f; });
  auto hi = std::upper_bound(lo, t.rows.end(), frame,
                             [](int f, const table::Row& r) { return f < r.frame; });
  return {lo, hi};
}

int cameraAt(const table::Table& t, int frame) {
  for (const auto& s : t.shots)
    if (frame >= s.first && frame <= s.last)
      for (const auto& o : t.objects)
        if (o.kind == table::ObjectKind::Camera && o.name == s.camera) return o.code;
  for (const auto& o : t.objects)
    if (o.kind == table::ObjectKind::Camera) return o.code;
  return 0;
}

int imageHeight(const table::Table& t, int width) {
  if (t.fieldW <= 0) return std::max(1, width);
  return std::max(1, int(static_cast<long long>(width) * t.fieldH / t.fieldW));
}

Scene sceneAt(const TableScenes& sc, int frame, const FrameView& view) {
  const table::Table& t = *sc.table;
  Scene scene;
  scene.models = sc.models;
  scene.instances = sc.staticInstances;
  scene.background = vec(t.models.stage.background);
  scene.ambient = vec(t.models.stage.ambient);
  scene.fog.density = t.models.stage.fog;
  const int camera = view.camera ? view.camera : cameraAt(t, frame);
  if (!camera) throw std::runtime_error("the table has no camera");
  bool cameraSeen = false;
  for (const table::Row& row : rowsAt(t, frame)) {
    if (row.object < 1 || row.object > int(t.objects.size())) continue;
    const size_t i = size_t(row.object - 1);
    switch (t.objects[i].kind) {
      case table::ObjectKind::Camera:
        if (row.object == camera) {
          scene.camera = cameraFromRow(row, sc.aspect);
          cameraSeen = true;
        }
        break;
      case table::ObjectKind::Light: {
        Light l;
        l.origin = vec(row.position);
        l.intensity = row.intensity;
        if (const table::LightInfo* info = sc.lights[i]) {
          l.type = info->type == table::LightType::Point      ? LightType::Point
                   : info->type == table::LightType::Infinite ? LightType::Infinite
                                                              : LightType::Spot;
          l.colour = vec(info->colour);
          l.direction =
              info->aimByHeading ? viewDirection(row.heading, row.tilt) : vec(info->direction);
          l.spotAngle = info->spotAngle;
        }
        scene.lights.push_back(l);
        break;
      }
      case table::ObjectKind::Cast: {
        if (!row.visible || (!view.allCast && row.object != view.onlyCast)) break;
        auto it = sc.modelIndex.find(row.pose);
        if (it == sc.modelIndex.end())
          throw std::runtime_error(
              fmt::format("frame {}: '{}' shows pose '{}', which the table does not list", frame,
                          t.objects[i].name, row.pose));
        const table::CastInfo* cast = sc.cast[i];
        Instance inst;
        inst.model = it->second;
        inst.transform = castTransform(row, cast ? vec(cast->pivot) : Vec3(0.0));
        inst.overrides = overridesFor(sc, sc.models[size_t(it->second)], cast, row);
        scene.instances.push_back(std::move(inst));
        break;
      }
    }
  }
  if (!cameraSeen)
    throw std::runtime_error(fmt::format("frame {} has no row for camera '{}'", frame,
                                         t.objects[size_t(camera - 1)].name));
  return scene;
}

}  // namespace ctl::runtime
