#include "runtime/export/export_scene.h"

#include <algorithm>
#include <cmath>

#include "runtime/trace/frame_transform.h"

namespace ctl::runtime {
namespace {

template <class Track>
Track& trackFor(std::vector<Track>& tracks, const table::ObjectInfo& o, int frames) {
  for (auto& t : tracks)
    if (t.object == o.code) return t;
  Track t;
  t.object = o.code;
  t.name = o.name;
  t.frames.resize(size_t(frames));
  tracks.push_back(std::move(t));
  return tracks.back();
}

}  // namespace

ExportScene exportSceneOf(const table::Table& t, int first, int last) {
  ExportScene s;
  s.title = t.title;
  s.first = std::max(first, t.firstFrame);
  s.last = std::min(last, t.lastFrame);
  if (s.last < s.first) s.last = s.first;
  s.fps = t.fps;
  s.width = t.width;
  s.height = imageHeight(t, t.width);
  s.scenes = prepareScenes(t);
  s.aspect = s.scenes.aspect;
  s.background = vec(t.models.stage.background);
  s.ambient = vec(t.models.stage.ambient);
  s.fog = t.models.stage.fog;
  s.maxDepth = t.models.render.maxDepth;
  const int n = s.frameCount();
  // Every object gets its track in table order, whether or not a row names it.
  for (const auto& o : t.objects) {
    if (o.kind == table::ObjectKind::Cast) trackFor(s.cast, o, n);
    if (o.kind == table::ObjectKind::Camera) trackFor(s.cameras, o, n);
    if (o.kind == table::ObjectKind::Light) trackFor(s.lights, o, n);
  }
  for (auto& c : s.cast)
    if (const table::CastInfo* info = s.scenes.cast[size_t(c.object - 1)])
      c.pivot = vec(info->pivot);
  s.shotCamera.assign(size_t(n), -1);

  for (int f = s.first; f <= s.last; ++f) {
    const size_t k = size_t(f - s.first);
    const int shot = cameraAt(t, f);
    for (size_t i = 0; i < s.cameras.size(); ++i)
      if (s.cameras[i].object == shot) s.shotCamera[k] = int(i);
    const auto rows = rowsAt(t, f);
    bool hasCamera = false;
    for (const auto& r : rows)
      if (r.object == shot) hasCamera = true;
    if (!hasCamera) continue;  // sceneAt would refuse it; nothing of this frame is filmed
    // The runtime's own frame: instances after the set's are the visible cast members in
    // row order, lights are in row order.
    const Scene scene = sceneAt(s.scenes, f);
    size_t instance = s.scenes.staticInstances.size(), light = 0;
    for (const auto& r : rows) {
      if (r.object < 1 || r.object > int(t.objects.size())) continue;
      const table::ObjectInfo& o = t.objects[size_t(r.object - 1)];
      switch (o.kind) {
        case table::ObjectKind::Camera: {
          CameraSample& c = trackFor(s.cameras, o, n).frames[k];
          c.present = true;
          c.camera = cameraFromRow(r, s.aspect);
          c.frame = cameraFrame(c.camera, s.width, s.height);
          break;
        }
        case table::ObjectKind::Light: {
          LightTrack& track = trackFor(s.lights, o, n);
          LightSample& l = track.frames[k];
          l.present = true;
          l.light = scene.lights.at(light++);
          track.type = l.light.type;
          break;
        }
        case table::ObjectKind::Cast: {
          CastTrack& track = trackFor(s.cast, o, n);
          CastSample& c = track.frames[k];
          if (r.visible) {
            const Instance& inst = scene.instances.at(instance++);
            c.model = inst.model;
            c.transform = inst.transform;
            c.overrides = inst.overrides;
          } else {
            // Not in the picture, but still where its row says (a format that animates
            // motion keeps it moving; its visibility hides it).
            auto it = s.scenes.modelIndex.find(r.pose);
            if (it == s.scenes.modelIndex.end()) break;
            c.model = it->second;
            c.transform = castTransform(r, track.pivot);
            if (k > 0) c.overrides = track.frames[k - 1].overrides;
          }
          c.row = true;
          c.present = r.visible;
          c.position = vec(r.position);
          c.scale = r.scale;
          c.squash = r.squash;
          c.squashAxis = vec(r.squashAxis);
          c.shape = r.scale * squashMatrix(vec(r.squashAxis), r.squash);
          // A scale of 0 leaves no rotation to recover; the transform still says it all.
          if (std::abs(glm::determinant(c.shape)) > 1e-12)
            c.rotation = glm::dmat3(c.transform) * glm::inverse(c.shape);
          if (!r.visible) break;
          if (std::find(track.poses.begin(), track.poses.end(), c.model) == track.poses.end())
            track.poses.push_back(c.model);
          break;
        }
      }
    }
  }
  return s;
}

}  // namespace ctl::runtime
