#include "runtime/export/gltf_export.h"

#include <fmt/format.h>
#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <glm/gtc/quaternion.hpp>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "runtime/export/solid_mesh.h"

namespace ctl::runtime {
namespace {

// Controller's left-handed world to glTF's right-handed one: z negated.
Vec3 flip(const Vec3& v) {
  return {v.x, v.y, -v.z};
}
glm::dmat3 flip(const glm::dmat3& m) {
  const glm::dmat3 s(glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0), glm::dvec3(0, 0, -1));
  return s * m * s;
}

std::vector<double> quat(const glm::dmat3& rotation) {
  const glm::dquat q = glm::normalize(glm::quat_cast(rotation));
  return {q.x, q.y, q.z, q.w};
}

// The rotation that turns +y to the unit axis d (the shortest one).
glm::dmat3 yTo(const Vec3& axis) {
  const double len = glm::length(axis);
  if (!(len > 0.0)) return glm::dmat3(1.0);
  const Vec3 d = axis / len;
  const Vec3 y(0, 1, 0);
  const Vec3 c = glm::cross(y, d);
  const double s = glm::length(c), cosine = glm::dot(y, d);
  if (s < 1e-12)
    return cosine > 0 ? glm::dmat3(1.0)
                      : glm::dmat3(glm::dvec3(1, 0, 0), glm::dvec3(0, -1, 0), glm::dvec3(0, 0, -1));
  return glm::dmat3(glm::mat3_cast(glm::angleAxis(std::atan2(s, cosine), c / s)));
}

struct Builder {
  tinygltf::Model m;
  std::vector<unsigned char> bin;
  int times = -1;                           // the animation's input accessor
  std::vector<std::string> pointerTargets;  // by channel: "" or the JSON pointer
  std::map<std::string, int> materialIndex;

  int view(const void* data, size_t bytes, int target) {
    while (bin.size() % 4) bin.push_back(0);
    tinygltf::BufferView v;
    v.buffer = 0;
    v.byteOffset = bin.size();
    v.byteLength = bytes;
    if (target) v.target = target;
    const auto* p = static_cast<const unsigned char*>(data);
    bin.insert(bin.end(), p, p + bytes);
    m.bufferViews.push_back(v);
    return int(m.bufferViews.size() - 1);
  }

  // Floats in groups of `components`, with min and max (positions and times need them).
  int floats(const std::vector<float>& v, int components, int target = 0) {
    tinygltf::Accessor a;
    a.bufferView = view(v.data(), v.size() * sizeof(float), target);
    a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
    a.count = v.size() / size_t(components);
    a.type = components == 1   ? TINYGLTF_TYPE_SCALAR
             : components == 3 ? TINYGLTF_TYPE_VEC3
                               : TINYGLTF_TYPE_VEC4;
    a.minValues.assign(size_t(components), 1e300);
    a.maxValues.assign(size_t(components), -1e300);
    for (size_t i = 0; i < v.size(); ++i) {
      a.minValues[i % size_t(components)] =
          std::min(a.minValues[i % size_t(components)], double(v[i]));
      a.maxValues[i % size_t(components)] =
          std::max(a.maxValues[i % size_t(components)], double(v[i]));
    }
    m.accessors.push_back(a);
    return int(m.accessors.size() - 1);
  }

  int indices(const std::vector<std::uint32_t>& v) {
    tinygltf::Accessor a;
    a.bufferView =
        view(v.data(), v.size() * sizeof(std::uint32_t), TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    a.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    a.count = v.size();
    a.type = TINYGLTF_TYPE_SCALAR;
    m.accessors.push_back(a);
    return int(m.accessors.size() - 1);
  }

  int node(const std::string& name) {
    tinygltf::Node n;
    n.name = name;
    m.nodes.push_back(n);
    return int(m.nodes.size() - 1);
  }

  void extension(const std::string& name) {
    if (std::find(m.extensionsUsed.begin(), m.extensionsUsed.end(), name) == m.extensionsUsed.end())
      m.extensionsUsed.push_back(name);
  }

  // One sampled channel; a value the same at every frame goes on the node instead.
  // Returns false when it was constant.
  bool channel(int node, const std::string& path, const std::vector<double>& values, int components,
               bool step) {
    bool constant = true;
    for (size_t i = size_t(components); i < values.size(); ++i)
      if (std::abs(values[i] - values[i % size_t(components)]) > 1e-9) constant = false;
    if (constant && node >= 0) {
      const std::vector<double> v(values.begin(), values.begin() + components);
      tinygltf::Node& n = m.nodes[size_t(node)];
      if (path == "translation") n.translation = v;
      if (path == "rotation") n.rotation = v;
      if (path == "scale") n.scale = v;
      return false;
    }
    tinygltf::Animation& a = m.animations[0];
    tinygltf::AnimationSampler s;
    s.input = times;
    s.output = floats(std::vector<float>(values.begin(), values.end()), components);
    s.interpolation = step ? "STEP" : "LINEAR";
    a.samplers.push_back(s);
    tinygltf::AnimationChannel c;
    c.sampler = int(a.samplers.size() - 1);
    c.target_node = node;
    c.target_path = path;
    a.channels.push_back(c);
    pointerTargets.push_back("");
    return true;
  }

  // KHR_animation_pointer: a property other than a node's TRS (a colour, a lens, a light).
  void pointer(const std::string& target, const std::vector<double>& values, int components) {
    bool constant = true;
    for (size_t i = size_t(components); i < values.size(); ++i)
      if (std::abs(values[i] - values[i % size_t(components)]) > 1e-9) constant = false;
    if (constant) return;
    extension("KHR_animation_pointer");
    channel(-1, "pointer", values, components, false);
    pointerTargets.back() = target;
  }

  int material(const Material& mat, bool own, const std::string& name) {
    const std::string key =
        fmt::format("{}|{}|{}|{}|{}|{}|{}|{}", mat.colour[0], mat.colour[1], mat.colour[2],
                    mat.surface, mat.reflection, mat.mirror, mat.translucency, mat.refraction) +
        mat.name;
    if (!own) {
      auto it = materialIndex.find(key);
      if (it != materialIndex.end()) return it->second;
    }
    tinygltf::Material g;
    g.name = name;
    g.pbrMetallicRoughness.baseColorFactor = {mat.colour[0], mat.colour[1], mat.colour[2], 1.0};
    // Mirror reflection is a metal's; a Phong highlight's sharpness is a roughness.
    g.pbrMetallicRoughness.metallicFactor = std::clamp(mat.mirror, 0.0, 1.0);
    g.pbrMetallicRoughness.roughnessFactor =
        mat.reflection > 0 || mat.mirror > 0 ? std::sqrt(2.0 / (mat.shininess + 2.0)) : 1.0;
    if (mat.translucency > 0) {
      extension("KHR_materials_transmission");
      tinygltf::Value::Object t;
      t["transmissionFactor"] = tinygltf::Value(std::clamp(mat.translucency, 0.0, 1.0));
      g.extensions["KHR_materials_transmission"] = tinygltf::Value(t);
    }
    if (mat.refraction != 1.5) {
      extension("KHR_materials_ior");
      tinygltf::Value::Object t;
      t["ior"] = tinygltf::Value(mat.refraction);
      g.extensions["KHR_materials_ior"] = tinygltf::Value(t);
    }
    m.materials.push_back(g);
    const int i = int(m.materials.size() - 1);
    if (!own) materialIndex[key] = i;
    return i;
  }
};

struct MeshCache {
  std::map<std::pair<int, int>, std::pair<int, int>>
      solids;  // (model, solid) → (positions, indices)
  std::map<std::pair<int, std::vector<int>>, int> meshes;  // (model, materials) → mesh
};

std::pair<int, int> solidAccessors(Builder& b, MeshCache& cache, const std::vector<Model>& models,
                                   int model, int solid) {
  auto key = std::make_pair(model, solid);
  auto it = cache.solids.find(key);
  if (it != cache.solids.end()) return it->second;
  const Model& md = models[size_t(model)];
  const Mesh mesh = solidMesh(md, md.solids[size_t(solid)],
                              fmt::format("model '{}', display {}", md.name, solid + 1));
  std::vector<float> p;
  for (const Vec3& v : mesh.points) {
    const Vec3 f = flip(v);
    p.insert(p.end(), {float(f.x), float(f.y), float(f.z)});
  }
  std::vector<std::uint32_t> idx;
  for (const auto& t : mesh.triangles) idx.insert(idx.end(), {t[0], t[2], t[1]});  // mirrored
  const auto out = std::make_pair(b.floats(p, 3, TINYGLTF_TARGET_ARRAY_BUFFER), b.indices(idx));
  cache.solids[key] = out;
  return out;
}

int meshFor(Builder& b, MeshCache& cache, const std::vector<Model>& models, int model,
            const std::vector<int>& materials) {
  auto key = std::make_pair(model, materials);
  auto it = cache.meshes.find(key);
  if (it != cache.meshes.end()) return it->second;
  const Model& md = models[size_t(model)];
  tinygltf::Mesh mesh;
  mesh.name = md.name;
  for (size_t s = 0; s < md.solids.size(); ++s) {
    const auto [positions, indices] = solidAccessors(b, cache, models, model, int(s));
    tinygltf::Primitive p;
    p.attributes["POSITION"] = positions;
    p.indices = indices;
    p.material = materials[s];
    p.mode = TINYGLTF_MODE_TRIANGLES;
    mesh.primitives.push_back(p);
  }
  b.m.meshes.push_back(mesh);
  return cache.meshes[key] = int(b.m.meshes.size() - 1);
}

void addCast(Builder& b, MeshCache& cache, const ExportScene& s, const CastTrack& c,
             std::vector<ExportWarning>& warnings) {
  const std::vector<Model>& models = s.scenes.models;
  const auto held = heldSamples(c.frames);
  const int member = b.node(c.name);
  const int body = b.node(c.name + "/shape");
  b.m.nodes[size_t(member)].children.push_back(body);
  if (held.empty() || held[0] < 0) {  // never on screen
    b.m.nodes[size_t(member)].scale = {0, 0, 0};
    return;
  }
  std::vector<double> translation, rotation, bodyRotation, bodyScale, poseRotation;
  glm::dvec4 previous(0, 0, 0, 1), previousBody(0, 0, 0, 1);
  auto continuous = [](std::vector<double> q, glm::dvec4& prev) {
    if (q[0] * prev.x + q[1] * prev.y + q[2] * prev.z + q[3] * prev.w < 0)
      for (double& x : q) x = -x;
    prev = {q[0], q[1], q[2], q[3]};
    return q;
  };
  for (size_t k = 0; k < c.frames.size(); ++k) {
    const CastSample& x = c.frames[size_t(held[k])];
    const Vec3 t = flip(x.position + c.pivot);
    translation.insert(translation.end(), {t.x, t.y, t.z});
    auto q = continuous(quat(flip(x.rotation)), previous);
    rotation.insert(rotation.end(), q.begin(), q.end());
    // A = scale · V Λ Vᵀ with V taking y to the squash axis: the body turns by V and
    // scales by Λ, each pose turns back by Vᵀ.
    const bool squashed = x.squash != 1.0 && x.squash > 0.0;
    const glm::dmat3 v = squashed ? flip(yTo(x.squashAxis)) : glm::dmat3(1.0);
    auto qb = continuous(quat(v), previousBody);
    bodyRotation.insert(bodyRotation.end(), qb.begin(), qb.end());
    const double across = squashed ? 1.0 / std::sqrt(x.squash) : 1.0;
    const double along = squashed ? x.squash : 1.0;
    bodyScale.insert(bodyScale.end(), {x.scale * across, x.scale * along, x.scale * across});
    auto qp = quat(glm::transpose(v));
    poseRotation.insert(poseRotation.end(), qp.begin(), qp.end());
  }
  b.channel(member, "translation", translation, 3, false);
  b.channel(member, "rotation", rotation, 4, false);
  b.m.nodes[size_t(body)].translation = {-c.pivot.x, -c.pivot.y, c.pivot.z};
  b.channel(body, "rotation", bodyRotation, 4, false);
  b.channel(body, "scale", bodyScale, 3, false);

  // Materials by slot (a model material's name): the scheme's and colour keys' choice at the
  // first frame, and an own material with its colour animated when a key changes it.
  std::map<std::string, int> slotMaterial;
  for (int pose : c.poses)
    for (const Solid& solid : models[size_t(pose)].solids) {
      const std::string& slot = solid.material.name;
      if (slotMaterial.count(slot)) continue;
      std::vector<double> colours;
      const Material* first = nullptr;
      for (size_t k = 0; k < c.frames.size(); ++k) {
        const CastSample& x = c.frames[size_t(held[k])];
        const Material* mat = &solid.material;
        for (const auto& o : x.overrides)
          if (o.material == slot) mat = &o.replacement;
        if (!first) first = mat;
        colours.insert(colours.end(), {mat->colour[0], mat->colour[1], mat->colour[2], 1.0});
      }
      bool keyed = false;
      for (size_t i = 4; i < colours.size(); ++i)
        if (std::abs(colours[i] - colours[i % 4]) > 1e-9) keyed = true;
      const int index = b.material(*first, keyed, keyed ? c.name + "/" + slot : first->name);
      slotMaterial[slot] = index;
      if (keyed)
        b.pointer(fmt::format("/materials/{}/pbrMetallicRoughness/baseColorFactor", index), colours,
                  4);
      if (!first->texture.empty())
        warnings.push_back(
            {c.name, "texture",
             fmt::format("material '{}': the image '{}' is not exported", slot, first->texture)});
    }
  for (int pose : c.poses) {
    const Model& md = models[size_t(pose)];
    std::vector<int> materials;
    for (const Solid& solid : md.solids) materials.push_back(slotMaterial[solid.material.name]);
    const int n = b.node(c.name + "/" + md.name);
    b.m.nodes[size_t(n)].mesh = meshFor(b, cache, models, pose, materials);
    b.m.nodes[size_t(body)].children.push_back(n);
    std::vector<double> visible;
    for (const CastSample& x : c.frames) {
      const double v = x.present && x.model == pose ? 1.0 : 0.0;
      visible.insert(visible.end(), {v, v, v});
    }
    b.channel(n, "scale", visible, 3, true);
    b.channel(n, "rotation", poseRotation, 4, false);
  }
}

void addCamera(Builder& b, const ExportScene& s, const CameraTrack& c) {
  const auto held = heldSamples(c.frames);
  tinygltf::Camera cam;
  cam.name = c.name;
  cam.type = "perspective";
  cam.perspective.aspectRatio = s.aspect;
  cam.perspective.znear = 0.01;
  std::vector<double> yfov, translation, rotation;
  for (size_t k = 0; k < c.frames.size(); ++k) {
    if (held[k] < 0) break;
    const CameraFrame& f = c.frames[size_t(held[k])].frame;
    yfov.push_back(2.0 * std::atan(f.halfHeight));
    const Vec3 t = flip(f.position);
    translation.insert(translation.end(), {t.x, t.y, t.z});
    // glTF cameras look down their −z with +y up.
    const glm::dmat3 r(flip(f.right), flip(f.up), -flip(f.forward));
    auto q = quat(r);
    if (rotation.size() >= 4) {
      const double* p = &rotation[rotation.size() - 4];
      if (q[0] * p[0] + q[1] * p[1] + q[2] * p[2] + q[3] * p[3] < 0)
        for (double& x : q) x = -x;
    }
    rotation.insert(rotation.end(), q.begin(), q.end());
  }
  cam.perspective.yfov =
      yfov.empty() ? 2.0 * std::atan(std::tan(glm::radians(22.5)) / s.aspect) : yfov[0];
  b.m.cameras.push_back(cam);
  const int n = b.node(c.name);
  b.m.nodes[size_t(n)].camera = int(b.m.cameras.size() - 1);
  if (yfov.empty()) return;
  b.channel(n, "translation", translation, 3, false);
  b.channel(n, "rotation", rotation, 4, false);
  b.pointer(fmt::format("/cameras/{}/perspective/yfov", b.m.cameras.size() - 1), yfov, 1);
}

void addLight(Builder& b, const LightTrack& l, std::vector<ExportWarning>& warnings) {
  const auto held = heldSamples(l.frames);
  tinygltf::Light light;
  light.name = l.name;
  light.type = l.type == LightType::Point  ? "point"
               : l.type == LightType::Spot ? "spot"
                                           : "directional";
  std::vector<double> intensity, translation, rotation;
  for (size_t k = 0; k < l.frames.size(); ++k) {
    if (held[k] < 0) break;
    const Light& x = l.frames[size_t(held[k])].light;
    intensity.push_back(l.frames[k].present ? x.intensity : 0.0);
    const Vec3 t = flip(x.origin);
    translation.insert(translation.end(), {t.x, t.y, t.z});
    // glTF lights shine down their −z.
    const Vec3 back = -glm::normalize(flip(x.direction));
    const Vec3 helper = std::abs(back.y) < 0.9 ? Vec3(0, 1, 0) : Vec3(1, 0, 0);
    const Vec3 right = glm::normalize(glm::cross(helper, back));
    const auto q = quat(glm::dmat3(right, glm::cross(back, right), back));
    rotation.insert(rotation.end(), q.begin(), q.end());
    if (k == 0) {
      light.color = {x.colour.r, x.colour.g, x.colour.b};
      light.intensity = intensity[0];
      light.spot.outerConeAngle = glm::radians(0.5 * x.spotAngle);
      light.spot.innerConeAngle =
          light.spot.outerConeAngle * (1.0 - std::clamp(x.spotSoftness, 0.0, 1.0));
    }
  }
  if (l.type != LightType::Infinite)
    warnings.push_back({l.name, "intensity",
                        "glTF point and spot lights fall off with the square of the distance; "
                        "Controller's do not (the intensity is written as it is)"});
  b.m.lights.push_back(light);
  const int n = b.node(l.name);
  tinygltf::Value::Object ext;
  ext["light"] = tinygltf::Value(int(b.m.lights.size() - 1));
  b.m.nodes[size_t(n)].extensions["KHR_lights_punctual"] = tinygltf::Value(ext);
  if (intensity.empty()) return;
  b.channel(n, "translation", translation, 3, false);
  b.channel(n, "rotation", rotation, 4, false);
  b.pointer(
      fmt::format("/extensions/KHR_lights_punctual/lights/{}/intensity", b.m.lights.size() - 1),
      intensity, 1);
}

}  // namespace

GltfFiles writeGltf(const ExportScene& s, bool binary, const std::string& binName,
                    std::vector<ExportWarning>& warnings) {
  Builder b;
  b.m.asset.version = "2.0";
  b.m.asset.generator = "ctl export";
  b.m.animations.emplace_back();
  b.m.animations[0].name = s.title;
  std::vector<float> t;
  for (int f = s.first; f <= s.last; ++f) t.push_back(float(f / s.fps));
  b.times = b.floats(t, 1);
  MeshCache cache;

  for (const auto& c : s.cameras) addCamera(b, s, c);
  for (const auto& l : s.lights) addLight(b, l, warnings);
  std::map<int, std::vector<int>> setMaterials;
  for (const Instance& inst : s.scenes.staticInstances) {
    const Model& md = s.scenes.models[size_t(inst.model)];
    std::vector<int> materials;
    for (const Solid& solid : md.solids) {
      materials.push_back(b.material(solid.material, false, solid.material.name));
      if (!solid.material.texture.empty())
        warnings.push_back({md.name, "texture",
                            fmt::format("material '{}': the image '{}' is not exported",
                                        solid.material.name, solid.material.texture)});
    }
    const int n = b.node(md.name);
    const Vec3 at = flip(Vec3(inst.transform[3]));
    b.m.nodes[size_t(n)].translation = {at.x, at.y, at.z};
    b.m.nodes[size_t(n)].mesh = meshFor(b, cache, s.scenes.models, inst.model, materials);
  }
  for (const auto& c : s.cast) addCast(b, cache, s, c, warnings);

  if (s.fog > 0) warnings.push_back({"scene", "fog", "glTF has no fog; it is not exported"});
  warnings.push_back({"scene", "ambient", "glTF has no ambient light; it is not exported"});
  if (s.background != Rgb(0.0))
    warnings.push_back(
        {"scene", "background", "glTF has no background colour; it is not exported"});
  std::vector<std::string> shotCameras;
  for (int c : s.shotCamera)
    if (c >= 0 && std::find(shotCameras.begin(), shotCameras.end(), s.cameras[size_t(c)].name) ==
                      shotCameras.end())
      shotCameras.push_back(s.cameras[size_t(c)].name);
  if (shotCameras.size() > 1)
    warnings.push_back({shotCameras[0], "shot",
                        fmt::format("glTF has no edit list: every camera is exported, but which "
                                    "one films each frame ({} cameras in shots) is not",
                                    shotCameras.size())});

  tinygltf::Scene scene;
  scene.name = s.title;
  for (size_t i = 0; i < b.m.nodes.size(); ++i) {
    bool child = false;
    for (const auto& n : b.m.nodes)
      if (std::find(n.children.begin(), n.children.end(), int(i)) != n.children.end()) child = true;
    if (!child) scene.nodes.push_back(int(i));
  }
  b.m.scenes.push_back(scene);
  b.m.defaultScene = 0;
  if (b.m.animations[0].channels.empty()) b.m.animations.clear();

  // tinygltf writes the JSON (the buffer is added after: its data goes in the .bin or the
  // GLB's BIN chunk); a pointer channel's target names no node, which tinygltf cannot omit.
  tinygltf::TinyGLTF writer;
  std::ostringstream json;
  if (!writer.WriteGltfSceneToStream(&b.m, json, !binary, false))
    throw std::runtime_error("tinygltf could not write the glTF");
  nlohmann::json doc = nlohmann::json::parse(json.str());
  if (doc.contains("animations"))
    for (auto& a : doc["animations"])
      for (size_t i = 0; i < a["channels"].size(); ++i)
        if (!b.pointerTargets[i].empty()) {
          auto& target = a["channels"][i]["target"];
          target.erase("node");
          target["extensions"]["KHR_animation_pointer"]["pointer"] = b.pointerTargets[i];
        }
  // tinygltf writes a zfar of 0; glTF's infinite projection is no zfar at all.
  if (doc.contains("cameras"))
    for (auto& c : doc["cameras"])
      if (c["perspective"].value("zfar", 1.0) == 0.0) c["perspective"].erase("zfar");
  while (b.bin.size() % 4) b.bin.push_back(0);
  nlohmann::json buffer = {{"byteLength", b.bin.size()}};
  if (!binary) buffer["uri"] = binName;
  doc["buffers"] = nlohmann::json::array({buffer});
  GltfFiles out;
  if (!binary) {
    out.main = doc.dump(1) + "\n";
    out.bin.assign(b.bin.begin(), b.bin.end());
    return out;
  }
  // GLB: a 12-byte header, the JSON chunk (space-padded), the BIN chunk.
  std::string text = doc.dump();
  while (text.size() % 4) text += ' ';
  auto u32 = [&](std::uint32_t v) {
    for (int i = 0; i < 4; ++i) out.main += char((v >> (8 * i)) & 0xff);
  };
  out.main = "glTF";
  u32(2);
  u32(std::uint32_t(12 + 8 + text.size() + 8 + b.bin.size()));
  u32(std::uint32_t(text.size()));
  u32(0x4E4F534A);
  out.main += text;
  u32(std::uint32_t(b.bin.size()));
  u32(0x004E4942);
  out.main.append(b.bin.begin(), b.bin.end());
  return out;
}

}  // namespace ctl::runtime
