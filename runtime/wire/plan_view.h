// The plan view (SPEC §9; thesis §2.4.1, §3.2–§3.3.1, §4.2.2, Figs 3.1–3.4, 4.1, 4.4):
// Controller's main screen. The set seen from above, and on it every track in its
// object's colour (red cameras, green cast, blue lights), the B-spline control vertices
// (small crosses, numbered as the script numbers them for `vertex i` edits), a square at
// each frame location, a short heading line from each camera frame location, and frame
// numbers at the keyed frames. A strip under the plan holds the title, a legend and a
// scale bar.
//
// Geometry (§2.4.1): the viewer is `height` above the scene centre on the ground, looking
// straight down, with a 1 x 1 screen one unit away (perspective), or an h x h screen
// (parallel) — either way the ground plane shows a field `height` set units across, +x
// to the right and +z up the picture, so heading 0 points up and positive headings turn
// clockwise. Tracks and frame locations lie on the ground and land at the same pixels in
// both projections; the set's models (drawn as a wire underlay, wire.h) show the
// difference: in perspective, things above the ground lean outward from the centre.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "runtime/image/image.h"
#include "runtime/image/raster.h"
#include "runtime/trace/scene.h"
#include "runtime/wire/wire.h"
#include "table/table.h"

namespace ctl::runtime {

struct PlanProjection {
  bool parallel = false;
  glm::dvec2 centre{0.0};  // the scene centre (x, z) under the viewer
  double ground = 0.0;     // the ground plane's height
  double height = 20.0;    // the viewer's height above the ground = the field's width
  int size = 1024;         // the plan is size x size pixels
};

// The pixel where a ground point (x, z) appears on the plan.
glm::dvec2 planPixel(const PlanProjection& p, glm::dvec2 ground);
// The inverse: the ground point under a plan pixel position.
glm::dvec2 planGround(const PlanProjection& p, glm::dvec2 pixel);
// The tracer's camera for a perspective plan (looking down, heading 0, lens 53.13°, a
// square screen), for a ray-traced underlay; and the wire view of either projection.
Camera planCamera(const PlanProjection& p);
WireView planWireView(const PlanProjection& p);

// A track as evaluated by the compiler (compiler/motion/track.h), in ground coordinates (x, z).
struct PlanTrack {
  std::string name;
  std::vector<glm::dvec2> points;           // the evaluated polyline, in drawing order
  std::vector<glm::dvec2> controlVertices;  // B-spline tracks: solved (and moved) vertices
  bool closed = false;
  std::vector<int> riders;  // codes of the objects moving along it, leader first;
                            // the first gives the track its colour, none: grey
};

struct PlanRequest {
  PlanProjection projection;
  std::optional<int> first, last;  // frame range; default the table's, clipped to it
  std::vector<int> frames;         // only these frames of the range (ascending); empty: all
  // Frames to number, per object code (the keyed frames: where a motion segment or key
  // begins); an object's first and last frames in range are always numbered.
  std::map<int, std::vector<int>> labelFrames;
  int labelEvery = 0;                    // also number every n-th frame (0: no)
  const Scene* underlay = nullptr;       // the set's models, drawn as a wire underlay
  const Image* underlayImage = nullptr;  // or a picture of the plan (size x size), e.g.
                                         // ray traced with planCamera; drawn first
  std::string subtitle;                  // the set and projection, for the title line
};

// Where the plan's pieces landed, for tests and for callers that annotate further.
struct PlanLayout {
  int stripTop = 0;  // the legend strip starts at this row (= projection.size)
  double pixelsPerUnit = 0.0;
  double scaleBarUnits = 0.0;  // the scale bar's length in set units
  double trackWidth = 0.0;     // pixels
  double squareSize = 0.0;     // frame-location squares, pixels across
  double headingLength = 0.0;  // camera heading lines, pixels
  std::vector<std::string> warnings;
};

// The colour of an object in every picture: red cameras, green cast, blue lights, the
// n-th object of a kind in a different shade.
Colour objectColour(table::ObjectKind kind, int nthOfKind);

// A projection that takes in every track point and frame location in [first, last]
// (and `extra` ground points), centred on them with a margin, `parallel` as the set says.
PlanProjection fitPlan(const table::Table& table, const std::vector<PlanTrack>& tracks,
                       std::optional<int> first, std::optional<int> last, bool parallel,
                       double ground, int size, const std::vector<glm::dvec2>& extra = {});

// The plan picture: projection.size wide, the plan square on top of the legend strip.
Image renderPlan(const table::Table& table, const std::vector<PlanTrack>& tracks,
                 const PlanRequest& request, PlanLayout* layout = nullptr);

}  // namespace ctl::runtime
