// From the animation table to the tracer's scene, one frame at a time (SPEC §2: the
// runtime reads only the table). The table's models section becomes runtime models once
// per render (prepareScenes); each frame then takes the camera of its live shot, the
// lights from their rows, the set's static models, and every visible cast member placed
// by its row's frame transform (runtime/trace/frame_transform.h) with its pose, scheme and
// colour overrides.
#pragma once

#include <map>
#include <span>
#include <string>
#include <vector>

#include "runtime/trace/scene.h"
#include "table/table.h"

namespace ctl::runtime {

// What every frame of one table shares. It keeps a pointer to the table.
struct TableScenes {
  const table::Table* table = nullptr;
  std::vector<Model> models;              // one per table model, same order
  std::map<std::string, int> modelIndex;  // by name
  std::map<std::string, Material> materials;
  std::vector<Instance> staticInstances;        // the set's placed models
  std::vector<const table::LightInfo*> lights;  // by object code - 1; null: not a light
  std::vector<const table::CastInfo*> cast;     // by object code - 1; null: not listed
  double aspect = 50.0 / 36.0;                  // screen width / height (the field ratio)
};

// Throws std::runtime_error when the models section is inconsistent (a display over a
// primitive the model lacks, say).
TableScenes prepareScenes(const table::Table& table);

// The table's rows for one frame (rows are ordered by frame); empty when it has none.
std::span<const table::Row> rowsAt(const table::Table& table, int frame);

// The camera object (its code) that films `frame`: the shot holding it, else the first
// camera; 0 when the table has no camera.
int cameraAt(const table::Table& table, int frame);

// Which camera films a frame and which cast members are in it. The default is the
// picture itself: the live shot's camera and every visible cast member. The pencil test
// (§4.3.2) looks through a chosen camera at the set and one cast member, or none.
struct FrameView {
  int camera = 0;       // object code; 0: the camera of the shot holding the frame
  bool allCast = true;  // false: only the cast member `onlyCast` (none when 0)
  int onlyCast = 0;     // object code
};

// The scene of one frame. Throws std::runtime_error when the frame has no camera row, or
// a row names a pose model the table does not list.
Scene sceneAt(const TableScenes& scenes, int frame, const FrameView& view = {});

// The image height for a width: width × field height / field width (§4.5), at least 1.
int imageHeight(const table::Table& table, int width);

}  // namespace ctl::runtime
