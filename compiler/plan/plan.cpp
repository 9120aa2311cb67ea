#include "compiler/plan/plan.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <map>

#include "compiler/motion/mass.h"
#include "compiler/motion/motion_segment.h"
#include "compiler/motion/track.h"
#include "compiler/motion/verifier.h"
#include "compiler/plan/collisions.h"
#include "compiler/plan/effects_plan.h"
#include "compiler/plan/heading_keys.h"
#include "compiler/plan/keyframes.h"
#include "compiler/plan/scene_export.h"
#include "compiler/plan/track_def.h"
#include "table/limits.h"
#include "table/rotation.h"

namespace ctl {
using namespace decl;
namespace {

// §3.6.1 (iv): the default sudden-halt speed, units a frame per unit of the set's plan height.
constexpr double kSuddenHaltPerPlanUnit = 0.05;

// Where an object is along its track at each frame of its path.
struct PathFrames {
  const Track* track = nullptr;
  int first = 0;                      // frame of distances[0]
  std::vector<double> distances;      // one per frame from `first`
  std::vector<SourceRange> segments;  // the motion segment that placed each frame
  std::string follows;                // a shared path: the leader, and the path statement
  SourceRange followRange;
  int lag = 0;
  // A follower with a lag (its own or its leader's) is not on the stage before its turn: the
  // frame it comes on (§5.4.3 iv). Not set for a path of its own or a lag-0 chain.
  std::optional<int> enters;
  double at(int frame) const {
    if (distances.empty()) return 0;
    int i = std::clamp(frame - first, 0, int(distances.size()) - 1);
    return distances[i];
  }
  int last() const { return first + int(distances.size()) - 1; }
};

Origin originOf(Source s, const SourceRange& at, std::string detail) {
  Origin o;
  o.source = s;
  o.at = at;
  o.detail = std::move(detail);
  return o;
}

// One object's planned frames, from the scene's first frame to its last.
struct Planned {
  const Object* o = nullptr;
  int code = 0;
  std::vector<glm::dvec3> own;       // its own motion: path and height
  std::vector<glm::dvec3> position;  // after anticipation and wind
  std::vector<Origin> ground;        // where x, z came from
  Channel height, heading, tilt, zoom, screen, intensity, scale, squash;
  FrameEffects anticipation, wind, stagger;
  std::vector<glm::dvec3> squashAxis;  // object space
  std::vector<glm::dmat3> extra;       // the row's extra rotation, object space
  std::vector<std::string> pose;
  std::vector<Origin> poseOrigin;
  std::map<std::string, std::array<Channel, 3>> colours;  // material -> r, g, b
  std::map<std::string, int> colourFrom;                  // material -> first overridden index
};

class Planner {
 public:
  Planner(const Program& p, Diagnostics& d, Provenance* prov) : p_(p), d_(d), prov_(prov) {}

  std::optional<table::Table> run() {
    for (const auto& [name, def] : p_.tracks) buildTrack(def);
    for (const auto& path : p_.paths)
      if (path.follows.empty()) planPath(path);
    if (d_.hasErrors()) return {};
    for (const auto& path : p_.paths)
      if (!path.follows.empty()) follow(path, 0);
    // A scene without `end` lasts as long as its motion: bounded like an explicit `end`
    // (the checker's limit), as every frame planned costs memory.
    if (const int last = lastFrame(); last - p_.scene.start + 1 > table::kMaxSceneFrames) {
      d_.error(p_.scene.range,
               fmt::format("the scene's motion runs to frame {}, {} frames from its start "
                           "(frame {}); a scene has at most {} (docs/limits.md)",
                           last, last - p_.scene.start + 1, p_.scene.start, table::kMaxSceneFrames),
               DiagCode::FrameRange);
      return {};
    }
    return table();
  }

 private:
  void buildTrack(const TrackDef& def) {
    Outcome<Track> t = evaluateTrack(def);
    if (!t) {
      d_.error(def.range, fmt::format("track '{}': {}", def.name, t.error().message),
               DiagCode::BadTrack);
      return;
    }
    tracks_.emplace(def.name, std::move(*t));
  }

  void report(const SegmentResult& r, const Segment& seg) {
    for (Finding f : r.findings) {
      // The verifier's codes are in the registry (diagnostic_codes_test checks it).
      DiagCode code = diagCodeNamed(findingCode(f)).value_or(DiagCode::None);
      std::string msg(findingMessage(f));
      if (isError(f)) {
        d_.error(seg.range, msg, code);
      } else {
        // A segment's `nowarn` silences it in the diagnostics engine
        // (compiler/sema/forms/paths.cpp).
        std::string written(findingCode(f));
        std::replace(written.begin(), written.end(), '-', '_');
        d_.warning(seg.range, fmt::format("{} (silence with 'nowarn {}')", msg, written), code);
      }
    }
  }

  // §3.6.1 (iv): the speed above which a hold is a sudden halt scales with the set: the
  // scene's `sudden_halt`, else kSuddenHaltPerPlanUnit of the set's plan height (the height
  // its plan view sees the whole set from; 20 without a set, giving 1 unit a frame).
  MotionSettings motionSettings() const {
    MotionSettings m;
    double planHeight = 20;
    if (auto it = p_.sets.find(p_.scene.set); it != p_.sets.end())
      planHeight = it->second.viewerHeight;
    m.suddenHaltSpeed = p_.scene.suddenHalt.value_or(kSuddenHaltPerPlanUnit * planHeight);
    return m;
  }

  void planPath(const Path& path) {
    auto tr = tracks_.find(path.track);
    if (tr == tracks_.end()) return;  // its track had an error
    const Track& track = tr->second;
    const Object* obj = p_.find(path.object);
    double length = trackLength(track);
    const MotionSettings settings = motionSettings();
    MotionState state;
    std::vector<double> distances = {0.0};
    std::vector<SourceRange> segments = {path.segments.empty() ? path.range
                                                               : path.segments[0].range};
    for (const auto& seg : path.segments) {
      double L = 0;
      switch (seg.end.kind) {
        case SegmentEnd::Kind::None:
          break;
        case SegmentEnd::Kind::Length:
          L = seg.end.value;
          break;
        case SegmentEnd::Kind::Fraction:
          L = seg.end.value * length;
          break;
        case SegmentEnd::Kind::To:
          L = seg.end.value - state.distance;
          break;
        case SegmentEnd::Kind::End:
          L = length - state.distance;
          break;
        case SegmentEnd::Kind::Point:
          L = nearestOnTrack(track, {seg.end.point[0], seg.end.point[1]}, state.distance).distance -
              state.distance;
          break;
      }
      if (seg.end.kind != SegmentEnd::Kind::None && L <= 0 && seg.style != SegmentStyle::Hold) {
        d_.error(seg.range,
                 fmt::format("this segment ends where the object already is (distance {:.3f} of "
                             "{:.3f} along '{}')",
                             state.distance, length, path.track),
                 DiagCode::EmptySegment);
        return;
      }
      if (state.distance + L > length + 1e-9) {
        d_.error(
            seg.range,
            fmt::format("this segment runs past the end of track '{}' ({:.3f} + {:.3f} > {:.3f})",
                        path.track, state.distance, L, length),
            DiagCode::PastTrackEnd);
        return;
      }
      // §3.3.1: constant speed for n frames carries the speed it enters with.
      // Durations are frames by now (resolve converted them).
      std::optional<int> frames;
      if (seg.duration) frames = seg.duration->frames;
      if (seg.style == SegmentStyle::Constant && seg.end.kind == SegmentEnd::Kind::None && frames)
        L = state.speed * *frames;
      SegmentRequest q;
      q.frames = frames;
      q.length = L;
      q.land = seg.end.kind == SegmentEnd::Kind::End;  // `to end` lands on the track's end
      switch (seg.style) {
        case SegmentStyle::Accelerate:
          q.style = Style::Accelerate;
          break;
        case SegmentStyle::Decelerate:
          q.style = Style::Decelerate;
          break;
        case SegmentStyle::Constant:
          q.style = Style::Constant;
          break;
        case SegmentStyle::Hold:
          q.style = Style::Hold;
          break;
        case SegmentStyle::Ease:
          q.style = Style::AccelerateDecelerate;
          break;
        case SegmentStyle::Fair:
          q.style = seg.fairOut ? Style::AccelerateDecelerate : Style::Accelerate;
          q.fairingFrames = seg.fairIn ? seg.fairIn->frames : 0;
          if (seg.fairOut) q.fairingOutFrames = seg.fairOut->frames;  // §3.4.2: its own count
          break;
      }
      switch (seg.method) {
        case SegmentMethod::Default:
          q.method = Method::Default;
          break;
        case SegmentMethod::Trig:
          q.method = Method::Trigonometric;
          break;
        case SegmentMethod::Law:
          q.method = Method::Law;
          break;
        case SegmentMethod::Arithmetic:
          q.method = Method::ArithmeticProgression;
          break;
        case SegmentMethod::Fairing:
          q.method = Method::Fairing;
          break;
      }
      SegmentResult r;
      if (path.mass && seg.style != SegmentStyle::Constant && seg.style != SegmentStyle::Hold &&
          seg.end.kind == SegmentEnd::Kind::None) {
        MassRequest m;
        m.style = q.style;
        m.frames = frames.value_or(1);
        m.mass = obj && obj->mass ? *obj->mass : 1;
        m.method = path.massMethod == Path::MassMethod::A ? MassMethod::Scaled : MassMethod::Curves;
        m.curve = q.method;
        MassScale unit{path.massDistance > 0 ? path.massDistance : 10.0,
                       path.massTime ? path.massTime->frames : 25};
        r = planMassSegment(state, m, unit, {}, settings);
      } else {
        r = planSegment(state, q, settings);
      }
      report(r, seg);
      if (r.hasError()) return;
      if (r.state.distance > length + 1e-6) {
        d_.error(seg.range, fmt::format("the motion runs past the end of track '{}'", path.track),
                 DiagCode::PastTrackEnd);
        return;
      }
      distances.insert(distances.end(), r.distances.begin(), r.distances.end());
      segments.insert(segments.end(), r.distances.size(), seg.range);
      state = r.state;
    }
    // §5.4.4: double framing computes alternate frames and holds each for two. The path's last
    // frame is always computed, so the object ends where its segments put it.
    if (path.doubleFraming || p_.scene.doubleFraming)
      for (size_t i = 1; i + 1 < distances.size(); i += 2) distances[i] = distances[i - 1];
    PathFrames pf;
    pf.track = &track;
    pf.first = path.start ? path.start : p_.scene.start;
    pf.distances = std::move(distances);
    pf.segments = std::move(segments);
    warnIfCut(pf, path);
    paths_[path.object] = std::move(pf);
  }

  // A path whose motion goes on after the scene's `end` is cut there: say at which frame
  // and how much of the way is left, at the segment that was running then.
  void warnIfCut(const PathFrames& pf, const Path& path) {
    const int end = p_.scene.end;
    if (!end || pf.last() <= end || pf.distances.empty() || end < pf.first) return;
    const double left = pf.distances.back() - pf.at(end);
    if (left <= 1e-9) return;  // holding still after the end: nothing is lost
    const SourceRange& at = pf.segments[size_t(end - pf.first)];
    const std::string along =
        pf.follows.empty() ? "'" + path.track + "'" : "the path of '" + pf.follows + "'";
    d_.warning(at,
               fmt::format("the scene ends at frame {} with '{}' {:.3f} along {}: its path goes on "
                           "to frame {}, {:.3f} further (end the scene later, or the path sooner)",
                           end, path.object, pf.at(end), along, pf.last(), left),
               DiagCode::PathCutBySceneEnd);
  }

  // §5.4.3: a follower rides its leader's path, `lag` frames behind.
  void follow(const Path& path, int depth) {
    if (paths_.count(path.object) || depth > 64) return;
    for (const auto& other : p_.paths)
      if (other.object == path.follows && !other.follows.empty()) follow(other, depth + 1);
    auto lead = paths_.find(path.follows);
    if (lead == paths_.end()) return;
    PathFrames pf = lead->second;
    const int lag = path.lag ? path.lag->frames : 0;
    pf.first += lag;
    pf.follows = path.follows;
    pf.followRange = path.range;
    pf.lag = lag;
    if (pf.enters || lag > 0) pf.enters = pf.first;
    warnIfCut(pf, path);
    paths_[path.object] = std::move(pf);
  }

  // ------------------------------------------------------------ parameters
  int lastFrame() const {
    if (p_.scene.end) return p_.scene.end;
    int last = p_.scene.start;
    for (const auto& [name, pf] : paths_) last = std::max(last, pf.last());
    for (const auto& s : p_.shots) last = std::max(last, s.frames.last);
    for (const auto& o : p_.objects) {
      for (const auto& k : o.keys) last = std::max(last, k.frames.last);
      for (const auto& s : o.staggers) last = std::max(last, s.frames.last);
      for (const auto& a : o.anticipations) last = std::max(last, a.frames.last);
    }
    for (const auto& w : p_.winds)
      if (w.frames) last = std::max(last, w.frames->last);
    return last;
  }

  double ground() const {
    if (auto it = p_.sets.find(p_.scene.set); it != p_.sets.end()) return it->second.ground;
    return 0;
  }

  static std::vector<const Key*> keysOf(const Object& o, Param p) {
    std::vector<const Key*> out;
    for (const auto& k : o.keys)
      if (k.param == p) out.push_back(&k);
    return out;
  }

  static Initial initial(const Object& o, Param p, double value) {
    auto it = o.declared.find(p);
    return {value, it == o.declared.end() ? SourceRange{} : it->second};
  }

  // A plain scalar parameter: the interpolation curves; gravity for height only (§5.3.4).
  Channel scalar(const Object& o, Param p, double value) {
    Gravity g{p_.gravity.value_or(kDefaultGravity), o.airResistance, ground()};
    auto fill = [&](const Key& k, double start, double speed) {
      if (k.interp == decl::Interp::Gravity && p != Param::Height) {
        KeyValues kv;
        kv.error = "gravity in-betweens are for height (§5.3.4)";
        return kv;
      }
      return scalarKey(k, start, speed, g);
    };
    return planChannel(first_, last_, initial(o, p, value), keysOf(o, p), fill, d_);
  }

  // x and z: along its path (§3.3), or where its block put it.
  void placeGround(Planned& pl) {
    const Object& o = *pl.o;
    auto it = paths_.find(o.name);
    auto at = o.declared.find(Param::Position);
    for (int f = first_; f <= last_; ++f) {
      glm::dvec3 p(o.position[0], 0, o.position[2]);
      Origin org;
      if (it != paths_.end()) {
        const PathFrames& pf = it->second;
        glm::dvec2 xz = pointAt(*pf.track, pf.at(f));
        p.x = xz.x;
        p.z = xz.y;
        int i = std::clamp(f - pf.first, 0, int(pf.segments.size()) - 1);
        org.source = Source::Path;
        org.at = pf.segments[size_t(i)];
        org.detail = f < pf.first    ? fmt::format("waiting: the path starts at frame {}", pf.first)
                     : f > pf.last() ? fmt::format("the path ended at frame {}", pf.last())
                                     : fmt::format("{:.3f} along the track", pf.at(f));
        if (!pf.follows.empty())
          org.detail += fmt::format(", riding {}'s path {} frames behind ({})", pf.follows, pf.lag,
                                    location(pf.followRange));
      } else if (at != o.declared.end()) {
        org.source = Source::Declared;
        org.at = at->second;
      }
      pl.own.push_back(p);
      pl.ground.push_back(org);
    }
  }

  void planOwnMotion(Planned& pl) {
    const Object& o = *pl.o;
    placeGround(pl);
    bool declared = o.declared.count(Param::Height) > 0;
    // §4.2.1: at the level of the ground plane until the animator sets a height.
    pl.height = scalar(o, Param::Height, declared ? o.position[1] : ground());
    for (size_t i = 0; i < pl.own.size(); ++i) pl.own[i].y = pl.height.values[i];

    size_t n = pl.own.size();
    pl.anticipation = anticipationsOf(o, pl.own, first_, d_);
    pl.wind = FrameEffects(n);
    if (o.kind == ObjectKind::Cast && !p_.winds.empty()) {
      if (!o.mass) {
        d_.warning(
            o.range,
            fmt::format("the wind does not move '{}': it has no mass (give it 'mass M'; above "
                        "4095 it is immune, §5.3.2)",
                        o.name),
            DiagCode::WindNoMass);
      } else {
        bool limited = false;
        pl.wind = windOn(p_.winds, *o.mass, first_, last_, limited);
        if (limited)
          d_.warning(
              o.range,
              fmt::format("the wind would tilt '{}' past 90deg; it is held at 90deg (toppling "
                          "is the animator's to draw, §5.3.2)",
                          o.name),
              DiagCode::WindTopples);
      }
    }
    // §5.3.2: the wind is applied after the animator's own motion.
    for (size_t i = 0; i < n; ++i)
      pl.position.push_back(pl.own[i] + pl.anticipation.offset[i] + pl.wind.offset[i]);
  }

  void planOrientation(Planned& pl) {
    const Object& o = *pl.o;
    HeadingContext ctx;
    auto index = [&](int f) { return size_t(std::clamp(f - first_, 0, last_ - first_)); };
    ctx.position = [&](int f) {
      glm::dvec3 p = pl.position[index(f)];
      return glm::dvec2(p.x, p.z);
    };
    ctx.target = [&](const std::string& name, int f) -> std::optional<glm::dvec2> {
      for (const auto& other : planned_)
        if (other.o->name == name) {
          glm::dvec3 p = other.position[index(f)];
          return glm::dvec2(p.x, p.z);
        }
      return std::nullopt;
    };
    auto path = paths_.find(o.name);
    ctx.tangent = [&](int f) -> std::optional<double> {
      if (path == paths_.end()) return std::nullopt;
      return tangentAt(*path->second.track, path->second.at(f)).headingDeg;
    };
    auto fill = [&](const Key& k, double start, double) { return headingKey(k, start, ctx); };
    pl.heading = planChannel(first_, last_, initial(o, Param::Heading, o.heading),
                             keysOf(o, Param::Heading), fill, d_);
    pl.tilt = scalar(o, Param::Tilt, o.tilt);
  }

  void planOthers(Planned& pl) {
    const Object& o = *pl.o;
    size_t n = pl.position.size();
    pl.zoom = scalar(o, Param::Zoom, o.lens);
    pl.screen = scalar(o, Param::Screen, o.screen);
    pl.intensity = scalar(o, Param::Intensity, o.intensity);
    // §4.2.5: a light fading in is dark until its fade begins.
    auto ik = keysOf(o, Param::Intensity);
    auto firstKey = std::min_element(ik.begin(), ik.end(), [](const Key* a, const Key* b) {
      return a->frames.first < b->frames.first;
    });
    if (firstKey != ik.end() && (*firstKey)->fadeIn)
      for (int f = first_; f < (*firstKey)->frames.first && f <= last_; ++f) {
        size_t i = size_t(f - first_);
        pl.intensity.values[i] = 0;
        pl.intensity.origins[i] =
            originOf(Source::Computed, (*firstKey)->range, "dark before its fade in");
      }
    pl.scale = scalar(o, Param::Scale, o.scale);
    pl.squash = scalar(o, Param::Squash, 1.0);
    planColours(pl);
    planPose(pl);

    // The extra rotation in object space: E = Oᵀ·W·O·S, so that H·T·E = W·H·T·S — the wind
    // tilt after the object's own heading and tilt (§5.3.2), the stagger in its own space.
    pl.stagger = staggersOf(o, first_, last_, d_);
    for (size_t i = 0; i < n; ++i) {
      glm::dmat3 O = orientation(pl.heading.values[i], pl.tilt.values[i]);
      glm::dmat3 E = glm::transpose(O) * pl.wind.rotation[i] * O * pl.stagger.rotation[i];
      pl.extra.push_back(E);
      glm::dvec3 axis(0, 1, 0);
      if (pl.squash.values[i] != 1.0) {  // §6.3.1: along the direction of motion
        glm::dvec3 d = glm::normalize(motionDirection(pl.position, i));
        axis = glm::transpose(O * E) * d;
      }
      pl.squashAxis.push_back(axis);
    }
  }

  // §5.4.3 (i): a material's colour keyed on a cast member, each of r, g, b by the one rule.
  void planColours(Planned& pl) {
    const Object& o = *pl.o;
    std::map<std::string, std::vector<Key>> byMaterial;
    for (const auto& [material, colour] : o.materialColours) byMaterial[material];
    for (const auto& k : o.keys)
      if (k.param == Param::Colour) byMaterial[k.target].push_back(k);
    for (auto& [material, keys] : byMaterial) {
      // A key starts from the colour the member shows: the scheme's material when its
      // scheme replaces this one (as runtime/trace/scene_from_table.cpp draws it).
      auto scheme = o.scheme.find(material);
      auto m = p_.materials.find(scheme == o.scheme.end() ? material : scheme->second);
      Rgb base = m == p_.materials.end() ? Rgb{1, 1, 1} : m->second.colour;
      SourceRange where = m == p_.materials.end() ? SourceRange{} : m->second.range;
      int from = last_ + 1;
      // `color MATERIAL (r, g, b)` without frames: declared, and overridden from the start.
      if (auto c = o.materialColours.find(material); c != o.materialColours.end()) {
        base = c->second;
        where = o.materialColourRanges.at(material).first;
        from = first_;
      }
      for (int c = 0; c < 3; ++c) {
        std::vector<Key> component = keys;
        std::vector<const Key*> ptrs;
        for (auto& k : component) {
          if (k.fromVec) k.from = (*k.fromVec)[size_t(c)];
          k.to = k.vec[size_t(c)];
          ptrs.push_back(&k);
          from = std::min(from, k.frames.first);
        }
        auto fill = [&](const Key& k, double start, double speed) {
          return scalarKey(k, start, speed, Gravity{});
        };
        // Report a component's problems once, for r.
        Diagnostics quiet;
        pl.colours[material][size_t(c)] = planChannel(
            first_, last_, Initial{base[size_t(c)], where}, ptrs, fill, c == 0 ? d_ : quiet);
      }
      pl.colourFrom[material] = from - first_;
    }
  }

  // §2.4.2: the poses of the cycle in use at successive frames; a `pose` key names the cycle
  // for its frames (a later key wins where they overlap), the first cycle elsewhere. The first
  // cycle of a cast member on a path is its motion style: it moves on only on frames where the
  // member moved along the ground, so a robot holding still does not roll on the spot. A keyed
  // cycle, and the cycle of a member without a path (an alarm flashing), runs every frame.
  void planPose(Planned& pl) {
    const Object& o = *pl.o;
    if (o.kind != ObjectKind::Cast) return;
    size_t n = pl.position.size();
    const bool onPath = paths_.count(o.name) > 0;
    std::vector<bool> keyed(n, false);
    std::vector<std::string> cycle(n, o.cycle);
    pl.poseOrigin.assign(n, originOf(Source::Default, {}, fmt::format("cycle '{}'", o.cycle)));
    auto keys = keysOf(o, Param::Pose);
    std::stable_sort(keys.begin(), keys.end(),
                     [](const Key* a, const Key* b) { return a->frames.first < b->frames.first; });
    for (const Key* k : keys)
      for (int f = std::max(first_, k->frames.first); f <= std::min(last_, k->frames.last); ++f) {
        cycle[size_t(f - first_)] = k->target;
        keyed[size_t(f - first_)] = true;
        pl.poseOrigin[size_t(f - first_)] = originOf(
            Source::Keyed, k->range,
            fmt::format("cycle '{}', frames {}..{}", k->target, k->frames.first, k->frames.last));
      }
    auto moved = [&](size_t i) {
      const glm::dvec3 d = pl.own[i] - pl.own[i - 1];
      return std::hypot(d.x, d.z) > 1e-9;
    };
    int step = 0;
    for (size_t i = 0; i < n; ++i) {
      if (i == 0 || cycle[i] != cycle[i - 1])
        step = 0;  // a new cycle starts at its first pose
      else if (keyed[i] || !onPath || moved(i))
        ++step;
      const auto& poses = o.cycles.at(cycle[i]);
      pl.pose.push_back(poses[size_t(step) % poses.size()]);
      pl.poseOrigin[i].detail +=
          fmt::format(", pose {} of {}", step % int(poses.size()) + 1, poses.size());
    }
  }

  // ------------------------------------------------------------ diagnostics
  void checkCueCut() {
    for (const auto& o : p_.objects) {
      if (o.kind != ObjectKind::Cast) continue;
      if (o.cue && *o.cue > last_)
        d_.warning(
            o.range,
            fmt::format(
                "'{}' is cued at frame {}, after the scene's last frame ({}): it never appears",
                o.name, *o.cue, last_),
            DiagCode::NeverAppears);
      else if (o.cut && *o.cut < first_)
        d_.warning(
            o.range,
            fmt::format(
                "'{}' is cut at frame {}, before the scene's first frame ({}): it never appears",
                o.name, *o.cut, first_),
            DiagCode::NeverAppears);
    }
  }

  // §4.5: the edit list should cover the scene (resolve reports gaps between shots).
  void checkShotCoverage() {
    if (p_.shots.empty()) return;
    const auto& a = p_.shots.front();
    if (a.frames.first > first_)
      d_.warning(a.frames.range,
                 fmt::format("frames {}..{} are in no shot (the scene starts at frame {})", first_,
                             a.frames.first - 1, first_),
                 DiagCode::ShotGap);
    int end = first_ - 1;
    for (const auto& s : p_.shots) end = std::max(end, s.frames.last);
    if (end < last_)
      d_.warning(p_.shots.back().frames.range,
                 fmt::format("frames {}..{} are in no shot (the scene ends at frame {})", end + 1,
                             last_, last_),
                 DiagCode::ShotGap);
  }

  // §5.4.3 (iii): warn where cast members' bounding spheres overlap.
  void checkCollisions(const std::vector<std::vector<bool>>& visible) {
    if (!p_.collisionWarnings) return;
    std::vector<std::vector<Body>> bodies;
    std::vector<const Planned*> cast;
    for (size_t j = 0; j < planned_.size(); ++j) {
      const Planned& pl = planned_[j];
      if (pl.o->kind != ObjectKind::Cast) continue;
      auto m = p_.models.find(pl.o->model);
      ModelBound bound = m == p_.models.end() ? ModelBound{} : modelBound(m->second);
      glm::dvec3 pivot(pl.o->pivot[0], pl.o->pivot[1], pl.o->pivot[2]);
      std::vector<Body> frames;
      for (size_t i = 0; i < pl.position.size(); ++i) {
        double sq = pl.squash.values[i];
        glm::dmat3 R = orientation(pl.heading.values[i], pl.tilt.values[i]) * pl.extra[i];
        glm::dvec3 d = pl.squashAxis[i];
        glm::dmat3 Q = sq * glm::outerProduct(d, d) +
                       (glm::dmat3(1.0) - glm::outerProduct(d, d)) / std::sqrt(sq);
        Body b;
        // The frame transform (docs/table-format.md) of the bounding sphere's centre.
        b.centre = pl.position[i] + pivot + R * (pl.scale.values[i] * (Q * bound.centre) - pivot);
        b.radius = bound.radius * pl.scale.values[i] * std::max(sq, 1.0 / std::sqrt(sq));
        b.present = visible[j][i];
        frames.push_back(b);
      }
      bodies.push_back(std::move(frames));
      cast.push_back(&pl);
    }
    for (const auto& ov : overlaps(bodies, first_))
      d_.warning(
          p_.collisionRange,
          fmt::format("'{}' and '{}' may collide at frames {}..{}: their bounding spheres overlap",
                      cast[ov.a]->o->name, cast[ov.b]->o->name, ov.first, ov.last),
          DiagCode::Collision);
  }

  // ------------------------------------------------------------ the table
  void record(const Planned& pl) {
    if (!prov_) return;
    auto& m = prov_->objects[pl.code];
    const Object& o = *pl.o;
    std::vector<Origin> pos = pl.ground;
    for (size_t i = 0; i < pos.size(); ++i) {
      for (const auto& e : pl.anticipation.effects[i]) pos[i].effects.push_back(e);
      for (const auto& e : pl.wind.effects[i]) pos[i].effects.push_back(e);
    }
    m["position"] = std::move(pos);
    m["height"] = pl.height.origins;
    m["heading"] = pl.heading.origins;
    m["tilt"] = pl.tilt.origins;
    std::vector<Origin> rot(pl.position.size());
    for (size_t i = 0; i < rot.size(); ++i) {
      for (const auto& e : pl.stagger.effects[i]) rot[i].effects.push_back(e);
      for (const auto& e : pl.wind.effects[i]) rot[i].effects.push_back(e);
      if (!rot[i].effects.empty()) rot[i].source = Source::Computed;
    }
    m["rotation"] = std::move(rot);
    switch (o.kind) {
      case ObjectKind::Camera:
        m["zoom"] = pl.zoom.origins;
        m["screen"] = pl.screen.origins;
        break;
      case ObjectKind::Light:
        m["intensity"] = pl.intensity.origins;
        break;
      case ObjectKind::Cast: {
        m["pose"] = pl.poseOrigin;
        m["scale"] = pl.scale.origins;
        m["squash"] = pl.squash.origins;
        for (const auto& [material, ch] : pl.colours) m["colour " + material] = ch[0].origins;
        Origin vis;
        if (o.cue || o.cut) {
          vis.source = Source::Declared;
          vis.at = o.range;
          vis.detail = fmt::format("cue {}, cut {}", o.cue ? std::to_string(*o.cue) : "-",
                                   o.cut ? std::to_string(*o.cut) : "-");
        }
        std::vector<Origin> visible(pl.position.size(), vis);
        auto path = paths_.find(o.name);
        if (!o.cue && path != paths_.end() && path->second.enters) {
          const PathFrames& pf = path->second;
          Origin wait = originOf(
              Source::Computed, pf.followRange,
              fmt::format("not on the stage before its turn at frame {}: it rides {}'s path {} "
                          "frames behind (give it a 'cue' to wait in view)",
                          *pf.enters, pf.follows, pf.lag));
          for (int f = first_; f < *pf.enters && f <= last_; ++f)
            visible[size_t(f - first_)] = wait;
        }
        m["visible"] = std::move(visible);
        break;
      }
    }
  }

  // §4.5: a cast member is rendered from its cue to its cut. Without a cue, a follower with a
  // lag comes on when its turn comes (§5.4.3 iv): a procession does not wait stacked on the
  // start of its track.
  bool visibleAt(const Object& o, int f) const {
    if (o.cut && f > *o.cut) return false;
    if (o.cue) return f >= *o.cue;
    auto path = paths_.find(o.name);
    return path == paths_.end() || !path->second.enters || f >= *path->second.enters;
  }

  table::Row row(const Planned& pl, size_t i) {
    const Object& o = *pl.o;
    int f = first_ + int(i);
    table::Row r;
    r.frame = f;
    r.object = pl.code;
    r.position = {pl.position[i].x, pl.position[i].y, pl.position[i].z};
    r.heading = pl.heading.values[i];
    r.tilt = pl.tilt.values[i];
    AxisAngle e = axisAngleOf(pl.extra[i]);
    r.rotation = e.degrees;
    r.rotationAxis = {e.axis.x, e.axis.y, e.axis.z};
    switch (o.kind) {
      case ObjectKind::Camera:
        r.zoom = pl.zoom.values[i];
        r.screen = pl.screen.values[i];
        break;
      case ObjectKind::Light:
        r.intensity = pl.intensity.values[i];
        break;
      case ObjectKind::Cast: {
        r.scale = pl.scale.values[i];
        r.squash = pl.squash.values[i];
        r.squashAxis = {pl.squashAxis[i].x, pl.squashAxis[i].y, pl.squashAxis[i].z};
        r.pose = pl.pose[i];
        r.visible = visibleAt(o, f);
        for (const auto& [material, ch] : pl.colours)
          if (int(i) >= pl.colourFrom.at(material))
            r.colours.push_back({material, {ch[0].values[i], ch[1].values[i], ch[2].values[i]}});
        break;
      }
    }
    return r;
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
    first_ = t.firstFrame = p_.scene.start;
    last_ = t.lastFrame = lastFrame();
    if (prov_) prov_->firstFrame = first_;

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
      info.kind = o.kind;
      info.name = o.name;
      info.model = o.kind == ObjectKind::Cast ? o.model : "-";
      t.objects.push_back(info);
    }
    for (const auto& s : p_.shots) t.shots.push_back({s.camera, s.frames.first, s.frames.last});
    t.models = exportModels(p_, objects);
    checkCueCut();
    checkShotCoverage();

    // Every object's own motion first: headings that point, track or follow the tangent look at
    // where things finally are.
    planned_.clear();
    for (size_t i = 0; i < objects.size(); ++i) {
      Planned pl;
      pl.o = objects[i];
      pl.code = int(i) + 1;
      planOwnMotion(pl);
      planned_.push_back(std::move(pl));
    }
    for (auto& pl : planned_) planOrientation(pl);
    for (auto& pl : planned_) planOthers(pl);

    size_t n = size_t(last_ - first_ + 1);
    std::vector<std::vector<table::Row>> rows(planned_.size());
    std::vector<std::vector<bool>> visible(planned_.size());
    for (size_t j = 0; j < planned_.size(); ++j) {
      for (size_t i = 0; i < n; ++i) {
        rows[j].push_back(row(planned_[j], i));
        visible[j].push_back(rows[j].back().visible);
      }
      // §5.4.4: a double-framed scene computes alternate frames and holds each for two; its
      // last frame is always computed, so the scene ends as planned.
      if (p_.scene.doubleFraming)
        for (size_t i = 1; i + 1 < n; i += 2) {
          table::Row held = rows[j][i - 1];
          held.frame = rows[j][i].frame;
          held.visible = rows[j][i].visible;
          rows[j][i] = std::move(held);
        }
      record(planned_[j]);
    }
    checkCollisions(visible);
    // Reserved: a film's table is millions of rows, and growing it by doubling
    // costs more in page faults than the planning itself (bench/bench_compile).
    t.rows.reserve(n * planned_.size());
    for (size_t i = 0; i < n; ++i)
      for (size_t j = 0; j < planned_.size(); ++j) t.rows.push_back(std::move(rows[j][i]));
    return t;
  }

  const Program& p_;
  Diagnostics& d_;
  Provenance* prov_ = nullptr;
  std::map<std::string, Track> tracks_;
  std::map<std::string, PathFrames> paths_;
  std::vector<Planned> planned_;
  int first_ = 0, last_ = 0;
};

}  // namespace

std::optional<table::Table> plan(const Program& program, Diagnostics& diags,
                                 Provenance* provenance) {
  Planner planner(program, diags, provenance);
  auto t = planner.run();
  if (diags.hasErrors()) return {};
  // The table holds what it writes: renderers take it as it is, no write and read back.
  if (t) table::canonicalise(*t);
  return t;
}

}  // namespace ctl
