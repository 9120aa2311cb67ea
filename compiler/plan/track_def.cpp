#include "compiler/plan/track_def.h"

namespace ctl {

Outcome<Track> evaluateTrack(const decl::TrackDef& def) {
  using decl::TrackForm;
  std::vector<glm::dvec2> pts;
  for (const auto& p : def.points) pts.push_back({p[0], p[1]});
  switch (def.kind) {
    case TrackForm::Polyline:
      return polylineTrack(pts, def.closed);
    case TrackForm::Freehand:
      return freehandTrack(pts);
    case TrackForm::Circle: {
      CircleSpec c;
      c.centre = {def.centre[0], def.centre[1]};
      c.radius = def.radius;
      c.startDeg = def.startAngle;
      c.direction = def.clockwise ? Turn::Clockwise : Turn::Anticlockwise;
      c.resolution = def.resolution;
      return circleTrack(c);
    }
    case TrackForm::BSpline: {
      std::vector<VertexMove> moves;
      for (const auto& [i, at] : def.overrides) moves.push_back({size_t(i), {at[0], at[1]}});
      return splineTrack(pts, def.closed, def.resolution, moves);
    }
  }
  return polylineTrack(pts);
}

}  // namespace ctl
