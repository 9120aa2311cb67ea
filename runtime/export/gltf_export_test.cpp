// The glTF export read back by a second reader, tinygltf's loader: the nodes, the motion
// sampled at each frame (equal to the table's frame transform), the pose switching, the
// camera's lens, the lights and materials.
#include "runtime/export/gltf_export.h"

#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <cmath>
#include <cstring>
#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json.hpp>

#include "runtime/export/export_test_scene.h"

namespace ctl::runtime {
namespace {

tinygltf::Model exportAndLoad(const ExportScene& s, std::vector<ExportWarning>& warnings,
                              nlohmann::json& json) {
  const GltfFiles f = writeGltf(s, true, "", warnings);
  tinygltf::TinyGLTF loader;
  tinygltf::Model m;
  std::string err, warn;
  const bool ok = loader.LoadBinaryFromMemory(&m, &err, &warn,
                                              reinterpret_cast<const unsigned char*>(f.main.data()),
                                              unsigned(f.main.size()));
  EXPECT_TRUE(ok) << err;
  // tinygltf 2.7 predates KHR_animation_pointer: it skips a channel whose target names no
  // node (glTF 2.0 allows it, §3.11 "When undefined, the animated object MAY be defined by
  // an extension"), and says so. Nothing else may be wrong.
  size_t skipped = 0;
  for (size_t at = 0; (at = err.find("`node` field is missing", at)) != std::string::npos; ++at)
    ++skipped;
  EXPECT_EQ(skipped, 3u) << err;
  // The JSON chunk, for what tinygltf 2.7 does not read.
  std::uint32_t length = 0;
  std::memcpy(&length, f.main.data() + 12, 4);
  json = nlohmann::json::parse(f.main.substr(20, length));
  return m;
}

int nodeNamed(const tinygltf::Model& m, const std::string& name) {
  for (size_t i = 0; i < m.nodes.size(); ++i)
    if (m.nodes[i].name == name) return int(i);
  ADD_FAILURE() << "no node " << name;
  return -1;
}

std::vector<float> floatsOf(const tinygltf::Model& m, int accessor) {
  const tinygltf::Accessor& a = m.accessors[size_t(accessor)];
  const tinygltf::BufferView& v = m.bufferViews[size_t(a.bufferView)];
  const int n = a.type == TINYGLTF_TYPE_SCALAR ? 1 : a.type == TINYGLTF_TYPE_VEC3 ? 3 : 4;
  const auto* p = reinterpret_cast<const float*>(m.buffers[size_t(v.buffer)].data.data() +
                                                 v.byteOffset + a.byteOffset);
  return {p, p + a.count * size_t(n)};
}

// The animated values of one node's path, or nothing.
std::vector<float> channelOf(const tinygltf::Model& m, int node, const std::string& path,
                             std::string* interpolation = nullptr) {
  for (const auto& a : m.animations)
    for (const auto& c : a.channels)
      if (c.target_node == node && c.target_path == path) {
        if (interpolation) *interpolation = a.samplers[size_t(c.sampler)].interpolation;
        return floatsOf(m, a.samplers[size_t(c.sampler)].output);
      }
  return {};
}

TEST(GltfExport, ReadsBackWithTheTablesMotion) {
  const table::Table t = exportTestTable();
  const ExportScene s = exportSceneOf(t, 1, 5);
  std::vector<ExportWarning> warnings;
  nlohmann::json json;
  const tinygltf::Model m = exportAndLoad(s, warnings, json);

  // cam, lamp, bot, its shape node and one node per pose.
  ASSERT_EQ(m.nodes.size(), 6u);
  ASSERT_EQ(m.animations.size(), 1u);
  const int bot = nodeNamed(m, "bot");
  const auto translation = channelOf(m, bot, "translation");
  ASSERT_EQ(translation.size(), 15u);
  for (int f = 1; f <= 5; ++f) {
    // Frame 4 is cut: it still moves with its row, hidden.
    EXPECT_NEAR(translation[size_t(3 * (f - 1))], 0.5 * f, 1e-6);
    EXPECT_NEAR(translation[size_t(3 * (f - 1) + 1)], 0.5, 1e-6);   // position + pivot
    EXPECT_NEAR(translation[size_t(3 * (f - 1) + 2)], -1.0, 1e-6);  // z negated
  }
  // The whole chain equals the table's frame transform at frame 3: world of the model
  // point (0, 1, 0).
  const auto rotation = channelOf(m, bot, "rotation");
  ASSERT_EQ(rotation.size(), 20u);
  const glm::dquat q(rotation[11], rotation[8], rotation[9], rotation[10]);
  const Vec3 p = Vec3(translation[6], translation[7], translation[8]) +
                 glm::mat3_cast(q) * (Vec3(0, 1, 0) - Vec3(0, 0.5, 0));
  const Vec3 expected = Vec3(s.cast[0].frames[2].transform * glm::dvec4(0, 1, 0, 1));
  EXPECT_NEAR(p.x, expected.x, 1e-6);
  EXPECT_NEAR(p.y, expected.y, 1e-6);
  EXPECT_NEAR(p.z, -expected.z, 1e-6);
  // The squash at frame 2: 0.8 along y, 1/√0.8 across.
  const auto scale = channelOf(m, nodeNamed(m, "bot/shape"), "scale");
  ASSERT_EQ(scale.size(), 15u);
  EXPECT_NEAR(scale[4], 0.8, 1e-6);
  EXPECT_NEAR(scale[3], 1 / std::sqrt(0.8), 1e-6);
  // The poses switch by STEP scale: block at 1-3, neither at 4 (cut), the ball at 5.
  std::string interpolation;
  const auto block = channelOf(m, nodeNamed(m, "bot/block"), "scale", &interpolation);
  EXPECT_EQ(interpolation, "STEP");
  const auto ball = channelOf(m, nodeNamed(m, "bot/ballpose"), "scale");
  ASSERT_EQ(block.size(), 15u);
  ASSERT_EQ(ball.size(), 15u);
  const float blockSeen[] = {1, 1, 1, 0, 0}, ballSeen[] = {0, 0, 0, 0, 1};
  for (size_t k = 0; k < 5; ++k) {
    EXPECT_EQ(block[3 * k], blockSeen[k]) << k;
    EXPECT_EQ(ball[3 * k], ballSeen[k]) << k;
  }
  // The times are frame / fps.
  const auto& a = m.animations[0];
  const auto times = floatsOf(m, a.samplers[0].input);
  ASSERT_EQ(times.size(), 5u);
  EXPECT_NEAR(times[0], 1 / 25.0, 1e-7);
  EXPECT_NEAR(times[4], 5 / 25.0, 1e-7);

  // The camera: yfov from the horizontal lens angle and the field's aspect.
  const int cam = nodeNamed(m, "cam");
  ASSERT_GE(m.nodes[size_t(cam)].camera, 0);
  const auto& persp = m.cameras[size_t(m.nodes[size_t(cam)].camera)].perspective;
  EXPECT_NEAR(persp.aspectRatio, 50.0 / 36.0, 1e-9);
  EXPECT_FALSE(json["cameras"][0]["perspective"].contains("zfar"));  // infinite, not 0
  EXPECT_NEAR(std::tan(persp.yfov / 2) * persp.aspectRatio, std::tan(glm::radians(41.0 / 2)), 1e-9);

  // The light, the materials and the keyed colour (a pointer channel: no node).
  ASSERT_EQ(m.lights.size(), 1u);
  EXPECT_EQ(m.lights[0].type, "point");
  std::vector<std::string> pointers;
  for (const auto& c : json["animations"][0]["channels"])
    if (c["target"]["path"] == "pointer") {
      EXPECT_FALSE(c["target"].contains("node"));
      pointers.push_back(c["target"]["extensions"]["KHR_animation_pointer"]["pointer"]);
    }
  ASSERT_EQ(pointers.size(), 3u);
  EXPECT_EQ(pointers[0], "/cameras/0/perspective/yfov");
  EXPECT_EQ(pointers[1], "/extensions/KHR_lights_punctual/lights/0/intensity");
  EXPECT_NE(pointers[2].find("/pbrMetallicRoughness/baseColorFactor"), std::string::npos);
  bool transmission = false;
  for (const auto& mat : m.materials)
    if (mat.extensions.count("KHR_materials_transmission")) transmission = true;
  EXPECT_TRUE(transmission);
  // What glTF cannot carry is said, with the object and property.
  bool falloff = false;
  for (const auto& w : warnings)
    if (w.object == "lamp" && w.property == "intensity") falloff = true;
  EXPECT_TRUE(falloff);
}

}  // namespace
}  // namespace ctl::runtime
