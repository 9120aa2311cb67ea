#include "compiler/plan/scene_export.h"

#include <set>

namespace ctl {
using namespace decl;
namespace {

table::Shape shapeOf(PrimitiveKind k) {
  switch (k) {
    case PrimitiveKind::Cone:
      return table::Shape::Cone;
    case PrimitiveKind::Cube:
      return table::Shape::Cube;
    case PrimitiveKind::Cylinder:
      return table::Shape::Cylinder;
    case PrimitiveKind::Ellipsoid:
      return table::Shape::Ellipsoid;
    case PrimitiveKind::Plane:
      return table::Shape::Plane;
    case PrimitiveKind::Sphere:
      return table::Shape::Sphere;
    case PrimitiveKind::Torus:
      return table::Shape::Torus;
  }
  return table::Shape::Sphere;
}

// The expression in prefix order: operator, left, right.
void prefix(const Csg& c, std::vector<table::CsgToken>& out) {
  table::CsgToken tok;
  switch (c.op) {
    case Csg::Op::Leaf:
      tok.primitive = c.primitive;
      out.push_back(tok);
      return;
    case Csg::Op::Union:
      tok.op = table::CsgToken::Op::Union;
      break;
    case Csg::Op::Intersection:
      tok.op = table::CsgToken::Op::Intersection;
      break;
    case Csg::Op::Difference:
      tok.op = table::CsgToken::Op::Difference;
      break;
  }
  out.push_back(tok);
  if (c.left) prefix(*c.left, out);
  if (c.right) prefix(*c.right, out);
}

table::Model modelOf(const Model& m) {
  table::Model out;
  out.name = m.name;
  for (const auto& p : m.primitives)
    out.primitives.push_back(
        {p.name, shapeOf(p.kind), p.center, p.rotation, p.scale, p.minorRadius});
  for (const auto& part : m.parts) {
    table::Display d;
    d.material = part.material;
    if (part.shape) prefix(*part.shape, d.shape);
    out.displays.push_back(std::move(d));
  }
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
      l.type = o.lightType == Object::LightType::Point      ? table::LightType::Point
               : o.lightType == Object::LightType::Infinite ? table::LightType::Infinite
                                                            : table::LightType::Spot;
      l.colour = o.color;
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
    const Material& mat = m->second;
    out.materials.push_back({mat.name, mat.color, mat.surface, mat.reflection, mat.mirror,
                             mat.translucency, mat.attenRate, mat.refraction, mat.texture});
  }
  return out;
}

}  // namespace ctl
