#include "runtime/export/usda_export.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <map>
#include <set>

#include "runtime/export/solid_mesh.h"

namespace ctl::runtime {
namespace {

std::string num(double v) {
  if (std::abs(v) < 1e-12) v = 0;
  return fmt::format("{:.9g}", v);
}

Vec3 flip(const Vec3& v) {
  return {v.x, v.y, -v.z};
}

// A Controller world-from-model matrix as USD's (row vectors, right-handed): S·M·S.
std::string matrix(const Mat4& m) {
  const Mat4 s = glm::scale(Mat4(1.0), Vec3(1, 1, -1));
  const Mat4 u = s * m * s;
  std::string out = "(";
  for (int c = 0; c < 4; ++c)
    out += fmt::format("{}({}, {}, {}, {})", c ? ", " : "", num(u[c][0]), num(u[c][1]),
                       num(u[c][2]), num(u[c][3]));
  return out + ")";
}

// A prim name: letters, digits and _; not starting with a digit.
std::string primName(const std::string& s) {
  std::string out;
  for (char c : s) out += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  if (out.empty() || std::isdigit(static_cast<unsigned char>(out[0]))) out = "_" + out;
  return out;
}

// A property with its value at every frame: a default value when it never changes.
std::string sampled(const std::string& indent, const std::string& decl,
                    const std::vector<std::string>& values, int first) {
  bool constant = std::all_of(values.begin(), values.end(),
                              [&](const std::string& v) { return v == values[0]; });
  if (constant) return fmt::format("{}{} = {}\n", indent, decl, values[0]);
  std::string out = fmt::format("{}{}.timeSamples = {{\n", indent, decl);
  for (size_t k = 0; k < values.size(); ++k)
    if (k == 0 || values[k] != values[k - 1] || k + 1 == values.size() ||
        values[k + 1] != values[k])
      out += fmt::format("{}    {}: {},\n", indent, first + int(k), values[k]);
  return out + indent + "}\n";
}

std::string colour(const Rgb& c) {
  return fmt::format("({}, {}, {})", num(c.r), num(c.g), num(c.b));
}

struct Writer {
  const ExportScene& s;
  std::vector<ExportWarning>& warnings;
  std::string materials;  // the /World/Materials scope's body
  std::set<std::string> materialNames;
  std::map<std::pair<int, int>, Mesh> meshes;

  // A material prim; `colours` time-samples its diffuse colour (one per frame), if given.
  std::string material(const Material& m, const std::string& name,
                       const std::vector<std::string>& colours = {}) {
    std::string prim = primName(name);
    if (materialNames.count(prim)) return "/World/Materials/" + prim;
    materialNames.insert(prim);
    const std::string path = "/World/Materials/" + prim;
    materials += fmt::format(
        "        def Material \"{0}\"\n        {{\n"
        "            token outputs:surface.connect = <{1}/Surface.outputs:surface>\n\n"
        "            def Shader \"Surface\"\n            {{\n"
        "                uniform token info:id = \"UsdPreviewSurface\"\n",
        prim, path);
    materials += colours.empty()
                     ? fmt::format("                color3f inputs:diffuseColor = {}\n",
                                   colour(vec(m.colour)))
                     : sampled("                ", "color3f inputs:diffuseColor", colours, s.first);
    materials += fmt::format(
        "                float inputs:metallic = {}\n"
        "                float inputs:roughness = {}\n"
        "                float inputs:opacity = {}\n"
        "                float inputs:ior = {}\n"
        "                token outputs:surface\n            }}\n        }}\n",
        num(std::clamp(m.mirror, 0.0, 1.0)),
        num(m.reflection > 0 || m.mirror > 0 ? std::sqrt(2.0 / (m.shininess + 2.0)) : 1.0),
        num(1.0 - std::clamp(m.translucency, 0.0, 1.0)), num(m.refraction));
    if (!m.texture.empty())
      warnings.push_back(
          {m.name, "texture", fmt::format("the image '{}' is not exported", m.texture)});
    return path;
  }

  const Mesh& mesh(int model, int solid) {
    auto key = std::make_pair(model, solid);
    auto it = meshes.find(key);
    if (it != meshes.end()) return it->second;
    const Model& md = s.scenes.models[size_t(model)];
    return meshes[key] = solidMesh(md, md.solids[size_t(solid)],
                                   fmt::format("model '{}', display {}", md.name, solid + 1));
  }

  // The model's solids as Mesh prims, each bound to its slot's material.
  std::string model(int index, const std::string& indent,
                    const std::map<std::string, std::string>& bound) {
    const Model& md = s.scenes.models[size_t(index)];
    std::string out;
    for (size_t i = 0; i < md.solids.size(); ++i) {
      const Mesh& m = mesh(index, int(i));
      std::string points, counts, indices;
      for (const Vec3& p : m.points) {
        const Vec3 f = flip(p);
        points +=
            fmt::format("{}({}, {}, {})", points.empty() ? "" : ", ", num(f.x), num(f.y), num(f.z));
      }
      for (const auto& t : m.triangles) {
        counts += counts.empty() ? "3" : ", 3";
        indices += fmt::format("{}{}, {}, {}", indices.empty() ? "" : ", ", t[0], t[2], t[1]);
      }
      out += fmt::format(
          "{0}def Mesh \"solid_{1}\"\n{0}{{\n"
          "{0}    int[] faceVertexCounts = [{2}]\n"
          "{0}    int[] faceVertexIndices = [{3}]\n"
          "{0}    point3f[] points = [{4}]\n"
          "{0}    uniform token subdivisionScheme = \"none\"\n"
          "{0}    rel material:binding = <{5}>\n"
          "{0}}}\n",
          indent, i + 1, counts, indices, points, bound.at(md.solids[i].material.name));
    }
    return out;
  }
};

}  // namespace

std::string writeUsda(const ExportScene& s, std::vector<ExportWarning>& warnings,
                      double metersPerUnit) {
  Writer w{s, warnings, {}, {}, {}};
  std::string body;
  const std::string in = "    ";

  // The set: its models where they are placed.
  for (size_t i = 0; i < s.scenes.staticInstances.size(); ++i) {
    const Instance& inst = s.scenes.staticInstances[i];
    const Model& md = s.scenes.models[size_t(inst.model)];
    std::map<std::string, std::string> bound;
    for (const Solid& solid : md.solids)
      bound[solid.material.name] = w.material(solid.material, solid.material.name);
    body += fmt::format(
        "{0}def Xform \"set_{1}_{2}\"\n{0}{{\n{0}    matrix4d xformOp:transform = {3}\n"
        "{0}    uniform token[] xformOpOrder = [\"xformOp:transform\"]\n",
        in, i + 1, primName(md.name), matrix(inst.transform));
    body += w.model(inst.model, in + "    ", bound) + in + "}\n";
  }

  for (const CastTrack& c : s.cast) {
    const auto at = heldSamples(c.frames);
    std::vector<std::string> transforms, visible;
    for (size_t k = 0; k < c.frames.size(); ++k) {
      transforms.push_back(at[k] < 0 ? matrix(Mat4(1.0))
                                     : matrix(c.frames[size_t(at[k])].transform));
      visible.push_back(c.frames[k].present ? "\"inherited\"" : "\"invisible\"");
    }
    body += fmt::format("{0}def Xform \"{1}\"\n{0}{{\n", in, primName(c.name));
    body += sampled(in + "    ", "matrix4d xformOp:transform", transforms, s.first);
    body += in + "    uniform token[] xformOpOrder = [\"xformOp:transform\"]\n";
    body += sampled(in + "    ", "token visibility", visible, s.first);
    // Materials by slot, after scheme and colour keys; a keyed colour gets its own material.
    std::map<std::string, std::string> bound;
    for (int pose : c.poses)
      for (const Solid& solid : s.scenes.models[size_t(pose)].solids) {
        const std::string& slot = solid.material.name;
        if (bound.count(slot)) continue;
        std::vector<std::string> colours;
        const Material* first = nullptr;
        for (size_t k = 0; k < c.frames.size(); ++k) {
          const Material* m = &solid.material;
          if (at[k] >= 0)
            for (const auto& o : c.frames[size_t(at[k])].overrides)
              if (o.material == slot) m = &o.replacement;
          if (!first) first = m;
          colours.push_back(colour(vec(m->colour)));
        }
        const bool keyed = std::any_of(colours.begin(), colours.end(),
                                       [&](const std::string& x) { return x != colours[0]; });
        bound[slot] = keyed ? w.material(*first, c.name + "_" + slot, colours)
                            : w.material(*first, first->name);
      }
    for (int pose : c.poses) {
      std::vector<std::string> shown;
      for (const CastSample& x : c.frames)
        shown.push_back(x.present && x.model == pose ? "\"inherited\"" : "\"invisible\"");
      body += fmt::format("\n{0}    def Xform \"pose_{1}\"\n{0}    {{\n", in,
                          primName(s.scenes.models[size_t(pose)].name));
      body += sampled(in + "        ", "token visibility", shown, s.first);
      body += w.model(pose, in + "        ", bound) + in + "    }\n";
    }
    body += in + "}\n";
  }

  // Cameras: 36 mm across; the focal length gives the lens angle across it.
  for (const CameraTrack& c : s.cameras) {
    const auto at = heldSamples(c.frames);
    std::vector<std::string> transforms, focal;
    for (size_t k = 0; k < c.frames.size(); ++k) {
      if (at[k] < 0) {
        transforms.push_back(matrix(Mat4(1.0)));
        focal.push_back("50");
        continue;
      }
      const CameraFrame& f = c.frames[size_t(at[k])].frame;
      // Camera space: x right, y up, looking down −z (USD's camera), in Controller's world.
      Mat4 m(1.0);
      m[0] = glm::dvec4(f.right, 0);
      m[1] = glm::dvec4(f.up, 0);
      m[2] = glm::dvec4(f.forward, 0);  // S·M·S turns this column into −z's image
      m[3] = glm::dvec4(f.position, 1);
      transforms.push_back(matrix(m));
      focal.push_back(num(18.0 / f.halfWidth));
    }
    body += fmt::format("{0}def Camera \"{1}\"\n{0}{{\n", in, primName(c.name));
    body += sampled(in + "    ", "float focalLength", focal, s.first);
    body +=
        fmt::format("{0}    float horizontalAperture = 36\n{0}    float verticalAperture = {1}\n",
                    in, num(36.0 / s.aspect));
    body += sampled(in + "    ", "matrix4d xformOp:transform", transforms, s.first);
    body += in + "    uniform token[] xformOpOrder = [\"xformOp:transform\"]\n" + in + "}\n";
  }

  for (const LightTrack& l : s.lights) {
    const auto at = heldSamples(l.frames);
    std::vector<std::string> transforms, intensity;
    Light first;
    if (!l.frames.empty() && at[0] >= 0) first = l.frames[size_t(at[0])].light;
    for (size_t k = 0; k < l.frames.size(); ++k) {
      const Light x = at[k] < 0 ? first : l.frames[size_t(at[k])].light;
      intensity.push_back(num(l.frames[k].present ? x.intensity : 0.0));
      // The light shines down its −z: in Controller's world, +z of its frame is the
      // direction, which S·M·S keeps as −z's image.
      const Vec3 d = glm::normalize(x.direction);
      const Vec3 helper = std::abs(d.y) < 0.9 ? Vec3(0, 1, 0) : Vec3(1, 0, 0);
      const Vec3 right = glm::normalize(glm::cross(helper, d));
      Mat4 m(1.0);
      m[0] = glm::dvec4(right, 0);
      m[1] = glm::dvec4(glm::cross(d, right), 0);
      m[2] = glm::dvec4(d, 0);
      m[3] = glm::dvec4(x.origin, 1);
      transforms.push_back(matrix(m));
    }
    const char* type = l.type == LightType::Infinite ? "DistantLight" : "SphereLight";
    body += fmt::format("{0}def {1} \"{2}\"", in, type, primName(l.name));
    if (l.type == LightType::Spot)
      body += fmt::format(" (\n{0}    prepend apiSchemas = [\"ShapingAPI\"]\n{0})", in);
    body += fmt::format("\n{0}{{\n{0}    color3f inputs:color = {1}\n", in, colour(first.colour));
    body += sampled(in + "    ", "float inputs:intensity", intensity, s.first);
    if (l.type != LightType::Infinite) body += in + "    bool treatAsPoint = 1\n";
    if (l.type == LightType::Spot)
      body += fmt::format(
          "{0}    float inputs:shaping:cone:angle = {1}\n{0}    float inputs:shaping:cone:softness "
          "= {2}\n",
          in, num(0.5 * first.spotAngle), num(first.spotSoftness));
    body += sampled(in + "    ", "matrix4d xformOp:transform", transforms, s.first);
    body += in + "    uniform token[] xformOpOrder = [\"xformOp:transform\"]\n" + in + "}\n";
    if (l.type != LightType::Infinite)
      warnings.push_back({l.name, "intensity",
                          "USD lights fall off with the square of the distance; Controller's do "
                          "not (the intensity is written as it is)"});
  }
  if (s.fog > 0) warnings.push_back({"scene", "fog", "USD has no fog; it is not exported"});
  std::set<int> shotCameras(s.shotCamera.begin(), s.shotCamera.end());
  shotCameras.erase(-1);
  if (shotCameras.size() > 1)
    warnings.push_back({s.cameras[size_t(*shotCameras.begin())].name, "shot",
                        "USD has no edit list: every camera is exported, but which one films "
                        "each frame is not"});

  std::string title;
  for (char c : s.title) title += c == '"' || c == '\\' ? std::string("\\") + c : std::string(1, c);
  return fmt::format(
             "#usda 1.0\n(\n    defaultPrim = \"World\"\n    doc = \"{}: exported by ctl export\"\n"
             "    endTimeCode = {}\n    framesPerSecond = {}\n    metersPerUnit = {}\n"
             "    startTimeCode = {}\n    timeCodesPerSecond = {}\n    upAxis = \"Y\"\n)\n\n"
             "def Xform \"World\"\n{{\n    def Scope \"Materials\"\n    {{\n",
             title, s.last, num(s.fps), num(metersPerUnit), s.first, num(s.fps)) +
         w.materials + "    }\n\n" + body + "}\n";
}

}  // namespace ctl::runtime
