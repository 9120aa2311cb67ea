// The checked program: what a script means, with every name resolved and every
// value in range. This is what motion planning reads; each entity carries the
// SourceRange it came from (pbrt's FileLoc) so later stages can still point at
// the script. Angles are degrees, times are frames (a Duration as written until resolve
// converts it), lengths are set units.
#pragma once

#include <array>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "compiler/syntax/source.h"
#include "table/csg.h"
#include "table/light.h"
#include "table/material.h"
#include "table/object_kind.h"
#include "table/shape.h"
#include "table/table.h"

// The declarations live in ctl::decl, apart from the math modules' own structs
// (ctl::Wind, ctl::Stagger, … are the computations; decl::Wind is what was written).
namespace ctl::decl {

using Vec3 = std::array<double, 3>;
using Vec2 = std::array<double, 2>;  // ground plane: x, z
using Rgb = std::array<double, 3>;

struct FrameRange {
  int first = 0, last = 0;
  SourceRange range;
};

// A time as the script writes it (docs/language.md §5: `12 frames`, `2 s`), with where its
// number is. resolve converts it to whole frames once, at the scene's frame rate
// (compiler/sema/units.h), and checks its range; the planner reads `frames`.
struct Duration {
  enum class Unit { Frames, Seconds } unit = Unit::Frames;
  double amount = 0;
  SourceRange range;
  int frames = 0;  // set by resolve
};

struct Scene {
  std::string title;
  int number = 1;
  int start = 1;  // initial frame
  int end = 0;    // last frame; 0 = the last frame any motion or key reaches
  double fps = 25;
  int fieldH = 36, fieldW = 50;  // §4.5: height to width, academy 36:50; height = width·H/W
  int width = 768;
  std::string set;  // the set in use
  SourceRange setRange;
  bool doubleFraming = false;  // §5.4.4: computed on alternate frames, each held twice
  // §3.6.1 (iv): `sudden_halt SPEED`, the speed (units a frame) above which a hold is a
  // sudden halt; absent, it scales with the set (plan/plan.cpp: kSuddenHaltPerPlanUnit).
  std::optional<double> suddenHalt;
  SourceRange range;
};

// The shared terms are the table's (table/): what a script declares is what the table
// carries, with where it was written.
struct Material : table::Material {
  SourceRange range;
};

struct Primitive : table::Primitive {
  SourceRange range;
};

using table::CsgOp;
using table::CsgTree;
using table::LightType;
using table::ObjectKind;
using table::Shape;

// One `display SHAPE made_of MATERIAL`: the table's display and where it was written.
struct ModelPart : table::Display {
  SourceRange range, materialRange;
};

struct Model {
  std::string name;
  std::vector<Primitive> primitives;
  std::vector<ModelPart> parts;
  std::string sourceFile;  // set when imported from an Appendix A description
  SourceRange range;
};

// A keyed parameter statement (§4.2): between two frame locations to an end
// value, or at one frame.
enum class Interp { Linear, Faired, Gravity, Constant, Accelerate, Decelerate };

enum class Param {
  Height,
  Heading,
  Tilt,
  Zoom,
  Screen,
  Intensity,
  Colour,
  Pose,
  Scale,
  Position,
  Squash,
};

enum class HeadingMode { Fixed, Point, Track, Revolve, Tangent, Pan };

struct Key {
  Param param = Param::Height;
  FrameRange frames;           // first == last: a single frame
  std::optional<double> from;  // explicit start value; else the existing value
  double to = 0;
  Vec3 vec{0, 0, 0};  // Position, Color (rgb)
  std::optional<Vec3> fromVec;
  Interp interp = Interp::Linear;
  bool interpGiven = false;
  HeadingMode heading = HeadingMode::Fixed;
  Vec2 point{0, 0};           // heading point
  std::string target;         // heading track: the cast member; color: material; pose: cycle
  bool clockwise = true;      // revolve
  double offset = 0;          // tangent offset
  bool gravityThrow = false;  // height gravity: throw (solve initial speed) vs fall
  bool fadeIn = false;        // intensity: `fade in` (dark before it)
  SourceRange range;
  SourceRange targetRange;  // where `target` is written (pose, color)
};

struct Stagger {
  FrameRange frames;
  int swings = 1;
  double angle = 0;  // maximum swing, degrees
  Vec3 axis{0, 0, 1};
  bool exponential = false;
  bool view = false;  // camera shake: the view point
  SourceRange range;
};

struct Anticipation {
  FrameRange frames;
  double distance = 0;  // wind-up opposite to the coming motion
  SourceRange range;
};

struct Object {
  ObjectKind kind = ObjectKind::Cast;
  std::string name;
  Vec3 position{0, 0, 0};
  double heading = 0, tilt = 0;
  std::vector<Key> keys;
  std::vector<Stagger> staggers;
  std::vector<Anticipation> anticipations;
  // Where each initial value was written (`at`, `height 2`, `lens 45deg`, …): the
  // status read-out's "declared" source. Position stands for `at`.
  std::map<Param, SourceRange> declared;
  SourceRange range;

  // Camera
  double lens = 45;  // lens (view) angle, degrees
  double screen = 0;

  // Cast
  std::string model;
  SourceRange modelRange;
  std::map<std::string, std::vector<std::string>> cycles;  // pose cycles: name -> models
  std::map<std::string, std::vector<SourceRange>>
      cycleRanges;    // where each of those models is named
  std::string cycle;  // the cycle used from the start
  Vec3 pivot{0, 0, 0};
  double scale = 1;
  std::optional<double> mass;
  double airResistance = 0;
  std::map<std::string, std::string> scheme;  // material overrides: model's -> ours
  std::map<std::string, std::pair<SourceRange, SourceRange>> schemeRanges;  // where both are named
  std::optional<int> cue, cut;
  // `color MATERIAL (r, g, b)` without frames: the material's starting colour on this member
  // (§4.2's initial value, as `height 2` is for height), and where it and its material are named.
  std::map<std::string, Rgb> materialColours;
  std::map<std::string, std::pair<SourceRange, SourceRange>> materialColourRanges;

  // Light
  LightType lightType = LightType::Point;
  Rgb colour{1, 1, 1};
  double intensity = 1;
  Vec3 direction{0, -1, 0};
  double spotAngle = 30;
};

enum class TrackForm { Polyline, Circle, Freehand, BSpline };

struct TrackDef {
  std::string name;
  TrackForm kind = TrackForm::Polyline;
  std::vector<Vec2> points;
  bool closed = false;
  int resolution = 10;
  Vec2 centre{0, 0};
  double radius = 1, startAngle = 0;
  bool clockwise = true;
  std::map<int, Vec2> overrides;  // control vertex i moved to a point (§3.2.3)
  SourceRange range;
};

enum class SegmentStyle { Accelerate, Decelerate, Constant, Hold, Ease, Fair };
enum class SegmentMethod { Default, Trig, Law, Arithmetic, Fairing };

struct SegmentEnd {
  enum class Kind { None, Length, Fraction, To, End, Point } kind = Kind::None;
  double value = 0;
  Vec2 point{0, 0};
};

struct Segment {
  SegmentStyle style = SegmentStyle::Constant;
  SegmentMethod method = SegmentMethod::Default;
  std::optional<Duration> duration;
  SegmentEnd end;
  std::optional<Duration> fairIn, fairOut;  // Fair: the in-fairing (required) and out-fairing
  SourceRange range, styleRange;            // the statement; its style word
};

struct Path {
  std::string object;
  std::string track;
  std::string follows;          // shared path: ride that object's path
  std::optional<Duration> lag;  // a shared path: frames behind the leader
  int start = 0;                // first frame; 0 = the scene's start
  bool mass = false;
  double massDistance = 0;           // a unit-mass object covers D …
  std::optional<Duration> massTime;  // … in this time
  enum class MassMethod { A, B } massMethod = MassMethod::B;
  bool doubleFraming = false;
  std::vector<Segment> segments;
  SourceRange range, objectRange, trackRange;
  SourceRange startRange, massRange;  // `from frame N`'s N; the `mass` statement
};

struct SetDef {
  std::string name;
  struct Placed {
    std::string model;
    Vec3 at{0, 0, 0};
    SourceRange range;
  };
  std::vector<Placed> models;
  double ground = 0;
  bool parallelPlan = false;
  double viewerHeight = 20;
  std::vector<Object> lights;  // the set's own lights (§4.5)
  Rgb background{0, 0, 0};
  Rgb ambient{0.1, 0.1, 0.1};  // light everywhere, times a material's colour and surface
  double fog = 0;
  SourceRange range;
};

struct Wind {
  int force = 0;                 // Beaufort
  double from = 0;               // direction the wind blows from, degrees
  std::optional<Duration> ramp;  // to the full tilt
  std::optional<double> scale;   // the drift's force scale, units/frame² per unit of S/mass
  std::optional<FrameRange> frames;
  SourceRange range;
};

struct Shot {
  std::string camera;
  FrameRange frames;
  SourceRange range;
};

struct RenderSettings {
  std::string renderer = "ray";
  int samples = 1;
  int maxDepth = 4;
  std::string output = "out/frame.####.png";
  SourceRange range;
};

struct Program {
  Scene scene;
  std::vector<const SourceFile*> files;
  std::map<std::string, Material> materials;
  std::map<std::string, Model> models;
  std::map<std::string, SetDef> sets;
  std::map<std::string, TrackDef> tracks;
  std::vector<Object> objects;  // cameras, cast, lights in script order
  std::vector<Path> paths;
  std::vector<Wind> winds;
  std::optional<double> gravity;  // units/frame²
  std::vector<Shot> shots;
  RenderSettings render;
  bool collisionWarnings = false;
  SourceRange collisionRange;  // the `collisions warn` statement

  const Object* find(const std::string& name) const;
};

}  // namespace ctl::decl

namespace ctl {
using decl::Program;
}  // namespace ctl
