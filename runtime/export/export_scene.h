// The scene as an exporter needs it (docs/export.md): not one frame, as the tracer
// wants, but every object over the exported frames, so that each format can write a
// node per cast member, camera and light with its motion sampled at every frame. It is
// built from the animation table only (SPEC §2), through the runtime's own reading of it
// (runtime/trace/scene_from_table.h): the models, materials, poses, schemes and colour
// keys an exported frame shows are the ones `ctl render` draws.
#pragma once

#include <string>
#include <vector>

#include "runtime/trace/camera.h"
#include "runtime/trace/scene_from_table.h"

namespace ctl::runtime {

// What a format cannot carry: written as "warning: OBJECT: PROPERTY: MESSAGE".
struct ExportWarning {
  std::string object, property, message;
  bool operator==(const ExportWarning&) const = default;
};

// One cast member at one frame.
struct CastSample {
  bool row = false;      // the frame has a row for it: the fields below are the row's
  bool present = false;  // … and it is visible (not cued in later or cut)
  int model = -1;        // the pose: index into ExportScene::scenes.models
  Mat4 transform{1.0};   // world-from-model (the row's frame transform)
  // The same transform in factors, for formats that animate translation, rotation and
  // scale: transform = T(position + pivot) · R · T(−pivot) · A, A = scale · squash.
  Vec3 position{0.0};
  glm::dmat3 rotation{1.0};  // heading · tilt · extra rotation
  glm::dmat3 shape{1.0};     // A: scale and the volume-keeping squash (symmetric)
  double scale = 1, squash = 1;
  Vec3 squashAxis{0.0, 1.0, 0.0};
  std::vector<MaterialOverride> overrides;  // scheme and colour keys, by model material
};

struct CastTrack {
  int object = 0;  // table object code
  std::string name;
  Vec3 pivot{0.0};
  std::vector<int> poses;  // every model it shows, in order of first use
  std::vector<CastSample> frames;
};

struct CameraSample {
  bool present = false;
  Camera camera;
  CameraFrame frame;  // unit right, up, forward after screen rotation; halfWidth = tan(lens/2)
};

struct CameraTrack {
  int object = 0;
  std::string name;
  std::vector<CameraSample> frames;
};

struct LightSample {
  bool present = false;
  Light light;
};

struct LightTrack {
  int object = 0;
  std::string name;
  LightType type = LightType::Point;
  std::vector<LightSample> frames;
};

struct ExportScene {
  std::string title;
  int first = 1, last = 1;  // the exported frames; tracks hold last - first + 1 samples
  double fps = 25;
  int width = 768, height = 553;  // the table's image size
  double aspect = 50.0 / 36.0;    // screen width / height
  TableScenes scenes;             // models (solids, materials) and the set's placed models
  Rgb background{0.0}, ambient{0.1};
  double fog = 0;
  int maxDepth = 4;  // bounces after the primary ray
  std::vector<CastTrack> cast;
  std::vector<CameraTrack> cameras;
  std::vector<LightTrack> lights;
  std::vector<int> shotCamera;  // per frame: index into cameras, -1 when none films it
  std::vector<ExportWarning> warnings;

  int frameCount() const { return last - first + 1; }
};

// The table's frames first..last (within the table's range). Throws std::runtime_error on
// an inconsistent table (the errors of prepareScenes and sceneAt).
ExportScene exportSceneOf(const table::Table& table, int first, int last);

// For formats that sample every frame: the index of the sample to use at frame k, its
// own, else the nearest present one before (or, at the start, after) it; -1 when there
// is none. A cast member's rows count even when it is hidden (its motion goes on; its
// visibility hides it).
template <class Sample>
std::vector<int> heldSamples(const std::vector<Sample>& frames) {
  auto has = [](const Sample& x) {
    if constexpr (requires { x.row; })
      return x.row;
    else
      return x.present;
  };
  std::vector<int> at(frames.size(), -1);
  int last = -1;
  for (size_t k = 0; k < frames.size(); ++k) {
    if (has(frames[k])) last = int(k);
    at[k] = last;
  }
  int next = -1;
  for (size_t k = frames.size(); k-- > 0;) {
    if (has(frames[k])) next = int(k);
    if (at[k] < 0) at[k] = next;
  }
  return at;
}

}  // namespace ctl::runtime
