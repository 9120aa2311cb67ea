#include "compiler/plan/scene_export.h"

#include <set>

namespace ctl {
using namespace decl;
namespace {

table::Model modelOf(const Model& m) {
  table::Model out;
  out.name = m.name;
  // The declarations are the table's terms: each is copied without where it was written.
  out.primitives.assign(m.primitives.begin(), m.primitives.end());
  out.displays.assign(m.parts.begin(), m.parts.end());
  return out;
}

// A spot light is aimed by heading and tilt when the script gives either, else by its
// direction.
bool aimedByHeading(const Object& o) {
  if (o.declared.count(Param::Heading) || o.declared.count(Param::Tilt)) return true;
  for (const auto& k : o.keys)
    if (k.param == Param::Heading || k.param == Param::Tilt) return true;
  return false;
}

}  // namespace

table::Models exportModels(const Program& p, const std::vector<const Object*>& objects) {
  table::Models out;
  out.render = {p.render.renderer, p.render.samples, p.render.maxDepth, p.render.output};

  std::set<std::string> models, materials;
  const SetDef* set = nullptr;
  if (auto it = p.sets.find(p.scene.set); it != p.sets.end()) set = &it->second;
  if (set) {
    out.stage.ground = set->ground;
    out.stage.parallelPlan = set->parallelPlan;
    out.stage.viewerHeight = set->viewerHeight;
    out.stage.background = set->background;
    out.stage.ambient = set->ambient;
    out.stage.fog = set->fog;
    for (const auto& placed : set->models) {
      out.stage.models.push_back({placed.model, placed.at});
      models.insert(placed.model);
    }
  }

  for (size_t i = 0; i < objects.size(); ++i) {
    const Object& o = *objects[i];
    int code = int(i) + 1;
    if (o.kind == ObjectKind::Light) {
      table::LightInfo l;
      l.object = code;
      l.type = o.lightType;
      l.colour = o.colour;
      l.direction = o.direction;
      l.aimByHeading = l.type == table::LightType::Spot && aimedByHeading(o);
      l.spotAngle = o.spotAngle;
      out.lights.push_back(l);
    } else if (o.kind == ObjectKind::Cast) {
      table::CastInfo c;
      c.object = code;
      c.pivot = o.pivot;
      for (const auto& [from, to] : o.scheme) {
        c.scheme.push_back({from, to});
        materials.insert(to);
      }
      out.cast.push_back(std::move(c));
      models.insert(o.model);
      for (const auto& [name, poses] : o.cycles) models.insert(poses.begin(), poses.end());
    }
  }

  for (const auto& name : models) {
    auto m = p.models.find(name);
    if (m == p.models.end()) continue;
    out.models.push_back(modelOf(m->second));
    for (const auto& part : m->second.parts) materials.insert(part.material);
  }
  for (const auto& name : materials) {
    auto m = p.materials.find(name);
    if (m == p.materials.end()) continue;
    out.materials.push_back(m->second);
  }
  return out;
}

}  // namespace ctl
