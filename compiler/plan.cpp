#include "compiler/plan.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "compiler/mass.h"
#include "compiler/motion_segment.h"
#include "compiler/track.h"
#include "compiler/verifier.h"

namespace ctl {
using namespace decl;
namespace {

// Where an object is along its track at each frame of its path.
struct PathFrames {
  const Track* track = nullptr;
  int first = 0;                   // frame of distances[0]
  std::vector<double> distances;  // one per frame from `first`
  double at(int frame) const {
    if (distances.empty()) return 0;
    int i = std::clamp(frame - first, 0, int(distances.size()) - 1);
    return distances[i];
  }
  int last() const { return first + int(distances.size()) - 1; }
};

class Planner {
 public:
  Planner(const Program& p, Diagnostics& d) : p_(p), d_(d) {}

  std::optional<table::Table> run() {
    rejectUnsupported();
    if (d_.hasErrors()) return {};
    for (const auto& [name, def] : p_.tracks) buildTrack(def);
    for (const auto& path : p_.paths)
      if (path.follows.empty()) planPath(path);
    if (d_.hasErrors()) return {};
    for (const auto& path : p_.paths)
      if (!path.follows.empty()) follow(path, 0);
    return table();
  }

 private:
  void unsupported(const SourceRange& at, const std::string& what) {
    d_.error(at, fmt::format("{} is checked but not supported yet by 'ctl compile'", what), "not-supported");
  }

  // Everything that checks but that this planner cannot place yet.
  void rejectUnsupported() {
    static const std::map<Param, const char*> names = {
        {Param::Height, "keyed 'height'"},   {Param::Heading, "keyed 'heading'"},
        {Param::Tilt, "keyed 'tilt'"},       {Param::Zoom, "'zoom'"},
        {Param::Screen, "keyed 'screen'"},   {Param::Intensity, "keyed 'intensity' (and 'fade')"},
        {Param::Color, "keyed 'color'"},     {Param::Pose, "'pose'"},
        {Param::Scale, "keyed 'scale'"},     {Param::Position, "keyed position"},
        {Param::Squash, "'squash'"}};
    for (const auto& o : p_.objects) {
      for (const auto& k : o.keys) unsupported(k.range, names.at(k.param));
      for (const auto& s : o.staggers) unsupported(s.range, "'stagger'");
      for (const auto& a : o.anticipations) unsupported(a.range, "'anticipate'");
    }
    for (const auto& w : p_.winds) unsupported(w.range, "'wind'");
    for (const auto& [name, m] : p_.models)
      if (!m.sourceFile.empty()) unsupported(m.range, "reading a model description file ('model … from')");
    for (const auto& path : p_.paths)
      for (const auto& s : path.segments)
        if (s.style == SegmentStyle::Fair && s.fairOut && s.fairOut != s.fairIn)
          unsupported(s.range, "a fairing with different in- and out-fairing");
    if (p_.collisionWarnings) unsupported(SourceRange{}, "'collisions warn'");
  }

  void buildTrack(const TrackDef& def) {
    std::vector<glm::dvec2> pts;
    for (const auto& p : def.points) pts.push_back({p[0], p[1]});
    Outcome<Track> t = [&]() -> Outcome<Track> {
      switch (def.kind) {
        case TrackForm::Polyline: return polylineTrack(pts, def.closed);
        case TrackForm::Freehand: return freehandTrack(pts);
        case TrackForm::Circle: {
          CircleSpec c;
          c.centre = {def.center[0], def.center[1]};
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
    }();
    if (!t) {
      d_.error(def.range, fmt::format("track '{}': {}", def.name, t.error().message), "bad-track");
      return;
    }
    tracks_.emplace(def.name, std::move(*t));
  }

  void report(const SegmentResult& r, const Segment& seg) {
    for (Finding f : r.findings) {
      std::string code(findingCode(f));
      std::string msg(findingMessage(f));
      if (isError(f)) {
        d_.error(seg.range, msg, code);
      } else if (std::find(seg.nowarn.begin(), seg.nowarn.end(), code) == seg.nowarn.end()) {
        std::string written = code;
        std::replace(written.begin(), written.end(), '-', '_');
        d_.warning(seg.range, fmt::format("{} (silence with 'nowarn {}')", msg, written), code);
      }
    }
  }

  void planPath(const Path& path) {
    auto tr = tracks_.find(path.track);
    if (tr == tracks_.end()) return;  // its track had an error
    const Track& track = tr->second;
    const Object* obj = p_.find(path.object);
    double length = trackLength(track);
    MotionState state;
    std::vector<double> distances = {0.0};
    for (const auto& seg : path.segments) {
      double L = 0;
      switch (seg.end.kind) {
        case SegmentEnd::Kind::None: break;
        case SegmentEnd::Kind::Length: L = seg.end.value; break;
        case SegmentEnd::Kind::Fraction: L = seg.end.value * length; break;
        case SegmentEnd::Kind::To: L = seg.end.value - state.distance; break;
        case SegmentEnd::Kind::End: L = length - state.distance; break;
        case SegmentEnd::Kind::Point:
          L = nearestOnTrack(track, {seg.end.point[0], seg.end.point[1]}, state.distance).distance - state.distance;
          break;
      }
      if (seg.end.kind != SegmentEnd::Kind::None && L <= 0 && seg.style != SegmentStyle::Hold) {
        d_.error(seg.range,
                 fmt::format("this segment ends where the object already is (distance {:.3f} of {:.3f} along '{}')",
                             state.distance, length, path.track),
                 "empty-segment");
        return;
      }
      if (state.distance + L > length + 1e-9) {
        d_.error(seg.range,
                 fmt::format("this segment runs past the end of track '{}' ({:.3f} + {:.3f} > {:.3f})", path.track,
                             state.distance, L, length),
                 "past-track-end");
        return;
      }
      // §3.3.1: constant speed for n frames carries the speed it enters with.
      if (seg.style == SegmentStyle::Constant && seg.end.kind == SegmentEnd::Kind::None && seg.frames)
        L = state.speed * *seg.frames;
      SegmentRequest q;
      q.frames = seg.frames;
      q.length = L;
      switch (seg.style) {
        case SegmentStyle::Accelerate: q.style = Style::Accelerate; break;
        case SegmentStyle::Decelerate: q.style = Style::Decelerate; break;
        case SegmentStyle::Constant: q.style = Style::Constant; break;
        case SegmentStyle::Hold: q.style = Style::Hold; break;
        case SegmentStyle::Ease: q.style = Style::AccelerateDecelerate; break;
        case SegmentStyle::Fair:
          q.style = seg.fairOut ? Style::AccelerateDecelerate : Style::Accelerate;
          q.fairingFrames = seg.fairIn;
          break;
      }
      switch (seg.method) {
        case SegmentMethod::Default: q.method = Method::Default; break;
        case SegmentMethod::Trig: q.method = Method::Trigonometric; break;
        case SegmentMethod::Law: q.method = Method::Law; break;
        case SegmentMethod::Arithmetic: q.method = Method::ArithmeticProgression; break;
        case SegmentMethod::Fairing: q.method = Method::Fairing; break;
      }
      SegmentResult r;
      if (path.mass && seg.style != SegmentStyle::Constant && seg.style != SegmentStyle::Hold &&
          seg.end.kind == SegmentEnd::Kind::None) {
        MassRequest m;
        m.style = q.style;
        m.frames = seg.frames.value_or(1);
        m.mass = obj && obj->mass ? *obj->mass : 1;
        m.method = path.massMethod == Path::MassMethod::A ? MassMethod::Scaled : MassMethod::Curves;
        m.curve = q.method;
        MassScale unit{path.massDistance > 0 ? path.massDistance : 10.0,
                       path.massFrames > 0 ? int(path.massFrames) : 25};
        r = planMassSegment(state, m, unit);
      } else {
        r = planSegment(state, q);
      }
      report(r, seg);
      if (r.hasError()) return;
      if (r.state.distance > length + 1e-6) {
        d_.error(seg.range, fmt::format("the motion runs past the end of track '{}'", path.track), "past-track-end");
        return;
      }
      distances.insert(distances.end(), r.distances.begin(), r.distances.end());
      state = r.state;
    }
    // §5.4.4: double framing computes alternate frames and holds each for two.
    if (path.doubleFraming || p_.scene.doubleFraming)
      for (size_t i = 1; i < distances.size(); i += 2) distances[i] = distances[i - 1];
    PathFrames pf;
    pf.track = &track;
    pf.first = path.start ? path.start : p_.scene.start;
    pf.distances = std::move(distances);
    paths_[path.object] = std::move(pf);
  }

  // §5.4.3: a follower rides its leader's path, `lag` frames behind.
  void follow(const Path& path, int depth) {
    if (paths_.count(path.object) || depth > 64) return;
    for (const auto& other : p_.paths)
      if (other.object == path.follows && !other.follows.empty()) follow(other, depth + 1);
    auto lead = paths_.find(path.follows);
    if (lead == paths_.end()) return;
    PathFrames pf = lead->second;
    pf.first += path.lag;
    paths_[path.object] = std::move(pf);
  }

  table::Table table() {
    table::Table t;
    t.sceneNumber = p_.scene.number;
    t.title = p_.scene.title;
    t.set = p_.scene.set.empty() ? "-" : p_.scene.set;
    t.fps = p_.scene.fps;
    t.fieldW = p_.scene.fieldW;
    t.fieldH = p_.scene.fieldH;
    t.width = p_.scene.width;
    t.firstFrame = p_.scene.start;
    int last = p_.scene.end;
    if (!last) {
      last = p_.scene.start;
      for (const auto& [name, pf] : paths_) last = std::max(last, pf.last());
      for (const auto& s : p_.shots) last = std::max(last, s.frames.last);
    }
    t.lastFrame = last;

    // §4.5: if the script defines no light, the set's own lights are used.
    std::vector<const Object*> objects;
    bool scriptLights = false;
    for (const auto& o : p_.objects) {
      objects.push_back(&o);
      scriptLights |= o.kind == ObjectKind::Light;
    }
    if (!scriptLights && !p_.scene.set.empty())
      if (auto it = p_.sets.find(p_.scene.set); it != p_.sets.end())
        for (const auto& l : it->second.lights) objects.push_back(&l);

    for (size_t i = 0; i < objects.size(); ++i) {
      const Object& o = *objects[i];
      table::ObjectInfo info;
      info.code = int(i) + 1;
      info.kind = o.kind == ObjectKind::Camera ? table::Kind::Camera
                  : o.kind == ObjectKind::Cast ? table::Kind::Cast
                                               : table::Kind::Light;
      info.name = o.name;
      info.model = o.kind == ObjectKind::Cast ? o.model : "-";
      t.objects.push_back(info);
    }
    for (const auto& s : p_.shots) t.shots.push_back({s.camera, s.frames.first, s.frames.last});

    for (int f = t.firstFrame; f <= t.lastFrame; ++f) {
      for (size_t i = 0; i < objects.size(); ++i) {
        const Object& o = *objects[i];
        table::Row r;
        r.frame = f;
        r.object = int(i) + 1;
        r.position = {o.position[0], o.position[1], o.position[2]};
        r.heading = o.heading;
        r.tilt = o.tilt;
        if (auto it = paths_.find(o.name); it != paths_.end()) {
          glm::dvec2 xz = pointAt(*it->second.track, it->second.at(f));
          r.position[0] = xz.x;
          r.position[2] = xz.y;
        }
        switch (o.kind) {
          case ObjectKind::Camera:
            r.zoom = o.lens;
            r.screen = o.screen;
            break;
          case ObjectKind::Light: r.intensity = o.intensity; break;
          case ObjectKind::Cast: {
            r.scale = o.scale;
            // §2.4.2: the poses of the cycle in use at successive frames.
            const auto& poses = o.cycles.at(o.cycle);
            r.pose = poses[size_t(f - t.firstFrame) % poses.size()];
            r.visible = (!o.cue || f >= *o.cue) && (!o.cut || f <= *o.cut);
            break;
          }
        }
        t.rows.push_back(std::move(r));
      }
    }
    return t;
  }

  const Program& p_;
  Diagnostics& d_;
  std::map<std::string, Track> tracks_;
  std::map<std::string, PathFrames> paths_;
};

}  // namespace

std::optional<table::Table> plan(const Program& program, Diagnostics& diags) {
  Planner planner(program, diags);
  auto t = planner.run();
  if (diags.hasErrors()) return {};
  return t;
}

}  // namespace ctl
