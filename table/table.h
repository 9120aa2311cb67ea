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

namespace ctl::table {

inline constexpr int kVersion = 1;

enum class Kind { Camera, Cast, Light };

struct ObjectInfo {
  int code = 0;  // 1-based, in script order; rows refer to objects by code
  Kind kind = Kind::Cast;
  std::string name;
  std::string model;  // cast: the model; camera/light: "-"
};

struct ColourOverride {
  std::string material;
  std::array<double, 3> rgb{0, 0, 0};
  bool operator==(const ColourOverride&) const = default;
};

using Vec3 = std::array<double, 3>;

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
  double squash = 1;                  // §6.3.1 squash (< 1) and stretch (> 1) along squashAxis
  Vec3 squashAxis{0, 1, 0};           // unit, object space
  double rotation = 0;                // extra rotation, degrees (stagger §5.3.3, wind §5.3.2)
  Vec3 rotationAxis{0, 1, 0};         // unit, object space
  bool visible = true;                // cue/cut: absent frames are not rendered
  std::vector<ColourOverride> colours;
  bool operator==(const Row&) const = default;
};

struct Shot {
  std::string camera;
  int first = 0, last = 0;
  bool operator==(const Shot&) const = default;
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
  std::vector<Row> rows;  // ordered by frame, then object code
};

std::string write(const Table& t);

struct ReadError {
  int line = 0;
  std::string message;
};

// Parses a table; on failure returns nothing and sets `error` (line and reason).
std::optional<Table> read(const std::string& text, ReadError& error);

// The number format every table uses: fixed, 6 decimals, no "-0".
std::string formatNumber(double v);
// A vector column: three numbers joined by commas, "0.000000,1.000000,0.000000".
std::string formatVec(const Vec3& v);

}  // namespace ctl::table
