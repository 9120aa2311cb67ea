#include "runtime/export/pov_export.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "runtime/trace/shapes.h"

namespace ctl::runtime {
namespace {

std::string num(double v) {
  if (std::abs(v) < 1e-12) v = 0;
  return fmt::format("{:.9g}", v);
}

std::string vec(const Vec3& v) {
  return fmt::format("<{}, {}, {}>", num(v.x), num(v.y), num(v.z));
}

// POV-Ray's matrix keyword: the linear part row by row for a row vector, then the
// translation; glm's columns are those rows.
std::string matrix(const Mat4& m) {
  return fmt::format("matrix <{}, {}, {}, {}, {}, {}, {}, {}, {}, {}, {}, {}>", num(m[0][0]),
                     num(m[0][1]), num(m[0][2]), num(m[1][0]), num(m[1][1]), num(m[1][2]),
                     num(m[2][0]), num(m[2][1]), num(m[2][2]), num(m[3][0]), num(m[3][1]),
                     num(m[3][2]));
}

// The unit primitives of scene.h, in POV-Ray's own shapes.
std::string unitShape(const Primitive& p) {
  switch (p.shape) {
    case Shape::Cone:
      return "cone { <0, -0.5, 0>, 1, <0, 0.5, 0>, 0";
    case Shape::Cube:
      return "box { <-0.5, -0.5, -0.5>, <0.5, 0.5, 0.5>";
    case Shape::Cylinder:
      return "cylinder { <0, -0.5, 0>, <0, 0.5, 0>, 1";
    case Shape::Ellipsoid:
    case Shape::Sphere:
      return "sphere { <0, 0, 0>, 1";
    case Shape::Plane:
      return "plane { y, 0";  // its inside is below: the half-space y <= 0
    case Shape::Torus:
      return fmt::format("torus {{ 1, {}", num(p.tube));
  }
  return "sphere { <0, 0, 0>, 1";
}

void csg(const Model& model, const CsgTree& tree, int node, std::string& out) {
  const CsgNode& n = tree.nodes.at(size_t(node));
  if (n.op == CsgOp::Leaf) {
    const Primitive& p = model.primitives.at(size_t(n.primitive));
    out += fmt::format("{} {} }}", unitShape(p), matrix(primitiveMatrix(p)));
    return;
  }
  out += n.op == CsgOp::Union          ? "union { "
         : n.op == CsgOp::Intersection ? "intersection { "
                                       : "difference { ";
  csg(model, tree, n.left, out);
  out += " ";
  csg(model, tree, n.right, out);
  out += " }";
}

// A material's distinct material names in the order its solids use them: the model
// macro's parameters.
std::vector<std::string> slotsOf(const Model& m) {
  std::vector<std::string> slots;
  for (const Solid& s : m.solids)
    if (std::find(slots.begin(), slots.end(), s.material.name) == slots.end())
      slots.push_back(s.material.name);
  return slots;
}

// Textures and interiors are declared once each, named by number; a key of their text.
struct Finishes {
  std::map<std::string, int> index;
  std::string declarations;

  int of(const Material& m) {
    const double filter = std::clamp(m.translucency, 0.0, 1.0);
    std::string text = fmt::format(
        "texture {{ pigment {{ rgbf <{}, {}, {}, {}> }} finish {{ ambient {} diffuse {} phong {} "
        "phong_size {} reflection {{ {} metallic }} }} }}",
        num(m.colour[0]), num(m.colour[1]), num(m.colour[2]), num(filter), num(m.surface),
        num(m.surface), num(m.reflection), num(m.shininess), num(m.mirror));
    std::string interior = fmt::format("interior {{ ior {}", num(m.refraction));
    if (m.attenRate > 0)  // fade_power 1001: POV-Ray's exponential fall-off
      interior += fmt::format(" fade_distance {} fade_power 1001", num(1.0 / m.attenRate));
    interior += " }";
    const std::string key = text + interior;
    auto it = index.find(key);
    if (it != index.end()) return it->second;
    const int i = int(index.size());
    index[key] = i;
    declarations += fmt::format("#declare Ctl_T{} = {} // {}\n#declare Ctl_I{} = {}\n", i, text,
                                m.name, i, interior);
    return i;
  }
};

// The model macro's arguments: each slot's material, after the instance's overrides.
std::string arguments(const Model& m, const std::vector<MaterialOverride>& overrides,
                      Finishes& finishes) {
  std::string out;
  for (const std::string& slot : slotsOf(m)) {
    const Material* material = nullptr;
    for (const Solid& s : m.solids)
      if (s.material.name == slot) material = &s.material;
    for (const auto& o : overrides)
      if (o.material == slot) material = &o.replacement;
    const int i = finishes.of(*material);
    out += fmt::format("{}Ctl_T{}, Ctl_I{}", out.empty() ? "" : ", ", i, i);
  }
  return out;
}

std::string camera(const CameraSample& c) {
  const CameraFrame& f = c.frame;
  // The image plane at distance 1 spans right and up: 2 tan(lens/2) wide.
  return fmt::format("camera {{ perspective location {} direction {} right {} up {} }}\n",
                     vec(f.position), vec(f.forward), vec(f.right * (2.0 * f.halfWidth)),
                     vec(f.up * (2.0 * f.halfHeight)));
}

std::string light(const Light& l) {
  const Rgb c = l.colour * l.intensity;
  switch (l.type) {
    case LightType::Point:
      return fmt::format("light_source {{ {} color rgb {} }}\n", vec(l.origin), vec(c));
    case LightType::Infinite: {
      const Vec3 d = glm::normalize(l.direction);
      return fmt::format("light_source {{ {} color rgb {} parallel point_at <0, 0, 0> }}\n",
                         vec(-d * 1.0e5), vec(c));
    }
    case LightType::Spot: {
      const double half = 0.5 * l.spotAngle;
      return fmt::format(
          "light_source {{ {} color rgb {} spotlight point_at {} radius {} falloff {} "
          "tightness 0 }}\n",
          vec(l.origin), vec(c), vec(l.origin + glm::normalize(l.direction)),
          num(half * (1.0 - std::clamp(l.spotSoftness, 0.0, 1.0))), num(half));
    }
  }
  return {};
}

}  // namespace

PovFiles writePov(const ExportScene& s, const std::string& povName, const std::string& imageStem,
                  std::vector<ExportWarning>& warnings) {
  const std::vector<Model>& models = s.scenes.models;
  std::string out = fmt::format(
      "// {}: exported by ctl export (docs/export.md). Render the frames with the .ini:\n"
      "//   povray {}.ini\n"
      "#version 3.7;\n"
      "global_settings {{ assumed_gamma 1.0 ambient_light rgb {} max_trace_level {} }}\n"
      "background {{ rgb {} }}\n",
      s.title, povName.substr(0, povName.rfind('.')), vec(s.ambient), s.maxDepth + 1,
      vec(s.background));
  if (s.fog > 0)
    out += fmt::format("fog {{ distance {} color rgb {} }}\n", num(1.0 / s.fog), vec(s.background));
  out += "#ifndef (Ctl_Frame) #declare Ctl_Frame = frame_number; #end\n\n";

  std::string body;
  for (size_t i = 0; i < models.size(); ++i) {
    const Model& m = models[i];
    const auto slots = slotsOf(m);
    std::string params;
    for (size_t k = 0; k < slots.size(); ++k)
      params += fmt::format("{}T{}, I{}", k ? ", " : "", k, k);
    body += fmt::format("// model '{}'\n#macro Ctl_Model{}({})\nunion {{\n", m.name, i, params);
    for (const Solid& solid : m.solids) {
      const size_t k =
          size_t(std::find(slots.begin(), slots.end(), solid.material.name) - slots.begin());
      body += "  object { ";
      csg(m, solid.tree, solid.tree.root, body);
      body += fmt::format(" texture {{ T{} }} interior {{ I{} }} }}\n", k, k);
      if (!solid.material.texture.empty())
        warnings.push_back({m.name, "texture",
                            fmt::format("material '{}': the image '{}' is not exported; the "
                                        "solid is its plain colour",
                                        solid.material.name, solid.material.texture)});
    }
    // An empty model still has to be an object.
    if (m.solids.empty()) body += "  sphere { <0, 0, 0>, 0 }\n";
    body += "}\n#end\n";
  }

  Finishes finishes;
  std::string set = "\n// the set\n";
  for (const Instance& inst : s.scenes.staticInstances)
    set += fmt::format("object {{ Ctl_Model{}({}) {} }}\n", inst.model,
                       arguments(models.at(size_t(inst.model)), inst.overrides, finishes),
                       matrix(inst.transform));

  std::string frames = "\n#switch (Ctl_Frame)\n";
  for (int f = s.first; f <= s.last; ++f) {
    const size_t k = size_t(f - s.first);
    frames += fmt::format("#case ({})\n", f);
    if (s.shotCamera[k] >= 0) {
      const CameraTrack& c = s.cameras[size_t(s.shotCamera[k])];
      if (c.frames[k].present) frames += "  // " + c.name + "\n  " + camera(c.frames[k]);
    }
    for (const LightTrack& l : s.lights)
      if (l.frames[k].present) frames += "  " + light(l.frames[k].light);
    for (const CastTrack& c : s.cast) {
      const CastSample& x = c.frames[k];
      if (!x.present) continue;
      frames += fmt::format("  object {{ Ctl_Model{}({}) {} }} // {}\n", x.model,
                            arguments(models.at(size_t(x.model)), x.overrides, finishes),
                            matrix(x.transform), c.name);
    }
    frames += "#break\n";
  }
  frames += "#end\n";

  PovFiles files;
  files.pov = out + finishes.declarations + "\n" + body + set + frames;
  files.ini = fmt::format(
      "; {}: exported by ctl export. Renders frames {}..{}: povray {}\n"
      "Input_File_Name={}\nOutput_File_Name={}\nOutput_File_Type=N\n"
      "Initial_Frame={}\nFinal_Frame={}\nWidth={}\nHeight={}\n"
      "Antialias=Off\nFile_Gamma=sRGB\nDisplay=Off\n",
      s.title, s.first, s.last, povName.substr(0, povName.rfind('.')) + ".ini", povName, imageStem,
      s.first, s.last, s.width, s.height);
  return files;
}

}  // namespace ctl::runtime
