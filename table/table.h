// The animation table: the one seam of the pipeline. The compiler ends here and
// the runtime starts here (§4.4: "All data files created by Controller can be
// loaded back"). A versioned, line-based text format with fixed column order
// and fixed number formatting, so that a diff of two tables shows exactly what
// changed; documented in docs/table-format.md. write(read(t)) == t, byte for byte.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "table/csg.h"
#include "table/light.h"
#include "table/material.h"
#include "table/object_kind.h"
#include "table/shape.h"
#include "table/vec3.h"

namespace ctl::table {

// 2: objects are named, not numbered, in the object, light, cast lines and the rows.
inline constexpr int kVersion = 2;

struct ObjectInfo {
  // 1-based place among the table's objects (script order); in memory only: the text
  // names objects, so adding one does not renumber the others' lines.
  int code = 0;
  ObjectKind kind = ObjectKind::Cast;
  std::string name;
  std::string model;  // cast: the model; camera/light: "-"
  bool operator==(const ObjectInfo&) const = default;
};

struct ColourOverride {
  std::string material;
  std::array<double, 3> rgb{0, 0, 0};
  bool operator==(const ColourOverride&) const = default;
};

// One object at one frame: every parameter the runtime needs. The object's frame
// transform (SPEC §4, thesis §4.5), applied to a model point p:
//   1. scale:    q = scale · Q · p, Q the volume-preserving squash along squash_axis
//   2. rotate about the pivot, in the object's own space: first the extra rotation
//      (stagger and wind tilt: `rotation` degrees about `rotationAxis`), then tilt,
//      then heading: r = pivot + H · T · E · (q − pivot)
//   3. translate: the world point is position + r
// so with no rotation the model's origin sits at `position`.
struct Row {
  int frame = 0;
  int object = 0;  // ObjectInfo::code
  Vec3 position{0, 0, 0};
  double heading = 0, tilt = 0;  // degrees (heading 0 = +z, positive toward +x)
  double zoom = 0;               // lens angle, degrees (cameras; 0 otherwise)
  double screen = 0;             // screen rotation, degrees (cameras)
  double intensity = 0;          // lights
  std::string pose = "-";        // cast: the pose model for this frame
  double scale = 1;
  double squash = 1;           // §6.3.1 squash (< 1) and stretch (> 1) along squashAxis
  Vec3 squashAxis{0, 1, 0};    // unit, object space
  double rotation = 0;         // extra rotation, degrees (stagger §5.3.3, wind §5.3.2)
  Vec3 rotationAxis{0, 1, 0};  // unit, object space
  bool visible = true;         // cue/cut: absent frames are not rendered
  std::vector<ColourOverride> colours;
  bool operator==(const Row&) const = default;
};

struct Shot {
  std::string camera;
  int first = 0, last = 0;
  bool operator==(const Shot&) const = default;
};

// ---------------------------------------------------------------- the models section
// Everything besides the rows that a frame needs to be rendered (SPEC §2: the runtime
// reads only the table): the materials and models in use, the set's static part, the
// lights' and cast members' fixed properties and the render settings. Only what the
// scene uses is written. Layout in docs/table-format.md.

struct Display {
  std::string material;
  CsgTree shape;  // one solid; written in prefix order
  bool operator==(const Display&) const = default;
};

struct Model {
  std::string name;
  std::vector<Primitive> primitives;
  std::vector<Display> displays;
  bool operator==(const Model&) const = default;
};

struct Placed {
  std::string model;
  Vec3 at{0, 0, 0};
  bool operator==(const Placed&) const = default;
};

// The set in use (its lights are objects): static models, ground level, plan view.
struct Stage {
  double ground = 0;
  bool parallelPlan = false;  // plan view projection: perspective or parallel
  double viewerHeight = 20;   // plan view's viewer height (§2.4.1)
  Vec3 background{0, 0, 0};
  double fog = 0;  // density per set unit
  std::vector<Placed> models;
  Vec3 ambient{0.1, 0.1, 0.1};  // light everywhere, times a material's colour and surface
  bool operator==(const Stage&) const = default;
};

// A light's fixed description; intensity, position, heading and tilt are in its rows.
struct LightInfo {
  int object = 0;  // ObjectInfo::code
  LightType type = LightType::Point;
  Vec3 colour{1, 1, 1};
  bool aimByHeading = false;  // spot: looks along the rows' heading and tilt, not `direction`
  Vec3 direction{0, -1, 0};   // the way the light travels (infinite, spot)
  double spotAngle = 30;      // spot: full cone angle, degrees
  bool operator==(const LightInfo&) const = default;
};

struct SchemeEntry {
  std::string from, to;  // the model's material, rendered as this one
  bool operator==(const SchemeEntry&) const = default;
};

// A cast member's fixed description; its model and pose are in its object line and rows.
struct CastInfo {
  int object = 0;  // ObjectInfo::code
  Vec3 pivot{0, 0, 0};
  std::vector<SchemeEntry> scheme;
  bool operator==(const CastInfo&) const = default;
};

struct RenderInfo {
  std::string renderer = "ray";  // ray | wire
  int samples = 1;               // per pixel
  int maxDepth = 4;              // bounces after the primary ray
  std::string output = "out/frame.####.png";
  bool operator==(const RenderInfo&) const = default;
};

struct Models {
  RenderInfo render;
  std::vector<Material> materials;  // by name
  std::vector<Model> models;        // by name
  Stage stage;
  std::vector<LightInfo> lights;  // by object code
  std::vector<CastInfo> cast;     // by object code
  bool operator==(const Models&) const = default;
};

struct Table {
  int sceneNumber = 1;
  std::string title;
  std::string set = "-";
  int firstFrame = 1, lastFrame = 1;
  double fps = 25;
  int fieldH = 36, fieldW = 50;  // §4.5: height to width
  int width = 768;
  std::vector<ObjectInfo> objects;
  std::vector<Shot> shots;
  Models models;
  std::vector<Row> rows;  // ordered by frame, then object code (the object lines' order)
  bool operator==(const Table&) const = default;
};

std::string write(const Table& t);
// The models section alone, exactly as write() puts it in the table (part of every
// frame's content hash, runtime/output/render_job.h); t's objects give the names.
std::string writeModels(const Table& t);
// One row, with its newline, exactly as write() puts it in the table.
std::string writeRow(const Table& t, const Row& r);

struct ReadError {
  int line = 0;
  std::string message;
};

// Parses a table; on failure returns nothing and sets `error` (line and reason).
std::optional<Table> read(const std::string& text, ReadError& error);

// The number format every table uses: fixed, 6 decimals, no "-0".
std::string formatNumber(double v);
// The value a table holds for v: the number its text reads back as (formatNumber's
// 6 decimals, never -0, 0 for a non-finite v), so canonical(v) writes as v does.
double canonical(double v);
// Every number of the table rounded by canonical(): the in-memory table is then the one
// read(write(t)) gives back, so a renderer that takes it directly makes the same frames
// as one that reads the written table. The planner ends with this; read() does it too.
void canonicalise(Table& t);
// A vector column: three numbers joined by commas, "0.000000,1.000000,0.000000".
std::string formatVec(const Vec3& v);

}  // namespace ctl::table
