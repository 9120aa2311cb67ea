#include "compiler/sema/resolve.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <set>

#include "compiler/sema/units.h"
#include "compiler/syntax/spelling.h"
#include "table/limits.h"

namespace ctl {
using namespace decl;
namespace {

template <class Map>
std::vector<std::string> keys(const Map& m) {
  std::vector<std::string> out;
  for (const auto& [k, v] : m) out.push_back(k);
  return out;
}

// "unknown model 'x' in pose cycle 'walk'; did you mean 'y'?" (`where` may be empty).
// A model, material or set the stdlib defines adds a note naming its import.
void unknown(Diagnostics& d, StdlibIndex* stdlib, const SourceRange& at, const std::string& what,
             const std::string& name, const std::vector<std::string>& candidates,
             const std::string& where = "") {
  std::string hint = closestMatch(name, candidates);
  d.error(at,
          fmt::format("unknown {} '{}'{}{}", what, name, where.empty() ? "" : " " + where,
                      hint.empty() ? "" : fmt::format("; did you mean '{}'?", hint)),
          DiagCode::UnknownName);
  if (stdlib && (what == "model" || what == "material" || what == "set"))
    if (auto file = stdlib->definition(what, name))
      d.note({}, fmt::format("{} '{}' is defined in {}: add `import \"{}\"`", what, name, *file,
                             *file));
}

// Where a name was written, else the statement.
const SourceRange& at(const SourceRange& name, const SourceRange& stmt) {
  return name.valid() ? name : stmt;
}

// A duration in whole frames, at the scene's frame rate (docs/language.md §5): the one
// place a time as written becomes frames. False, reported, when it is out of range.
bool toFrames(Duration& t, const Units& units, const char* what, Diagnostics& d) {
  const double frames = t.unit == Duration::Unit::Frames ? t.amount : units.framesIn(t.amount);
  if (frames < 0 || frames > table::kMaxFrame) {
    d.error(t.range, fmt::format("{} must be between 0 and {} frames", what, table::kMaxFrame),
            DiagCode::OutOfRange);
    return false;
  }
  t.frames = static_cast<int>(frames);
  return true;
}

// Every duration the script gives, converted; those that must last (a segment, a
// fairing, the mass facility's time) at least a frame, and a segment's fairings within it.
void durationsToFrames(Program& p, Diagnostics& d) {
  const Units units{p.scene.fps};
  auto lasts = [&](Duration& t, const char* what, const char* tooShort) {
    if (!toFrames(t, units, what, d)) return false;
    if (t.frames >= 1) return true;
    d.error(t.range, tooShort, DiagCode::OutOfRange);
    return false;
  };
  for (auto& path : p.paths) {
    if (path.lag) toFrames(*path.lag, units, "the lag", d);
    if (path.massTime)
      lasts(*path.massTime, "the time it takes", "the time must be at least 1 frame");
    for (auto& seg : path.segments) {
      if (seg.duration &&
          !lasts(*seg.duration, "the segment's duration", "a segment lasts at least 1 frame"))
        continue;
      if (seg.fairIn &&
          !lasts(*seg.fairIn, "the in-fairing", "the in-fairing lasts at least 1 frame"))
        continue;
      if (seg.fairOut &&
          !lasts(*seg.fairOut, "the out-fairing", "the out-fairing lasts at least 1 frame"))
        continue;
      // §3.4.2: in-fairing, steady speed, out-fairing, within the segment's frames.
      if (seg.duration && seg.fairIn &&
          seg.fairIn->frames + (seg.fairOut ? seg.fairOut->frames : 0) > seg.duration->frames)
        d.error(seg.styleRange, "the in- and out-fairing are longer than the segment",
                DiagCode::OutOfRange);
    }
  }
  for (auto& w : p.winds)
    if (w.ramp) toFrames(*w.ramp, units, "the tilt ramp", d);
}

}  // namespace

void resolve(Program& p, Diagnostics& d, StdlibIndex* stdlib) {
  durationsToFrames(p, d);
  std::map<std::string, const Object*> objects;
  std::vector<std::string> objectNames;
  for (const auto& o : p.objects) {
    objects[o.name] = &o;
    objectNames.push_back(o.name);
  }
  auto materialKnown = [&](const std::string& m) { return p.materials.count(m) > 0; };

  if (!p.scene.range.valid()) {
    // A library file (the stdlib) has no scene; only scripts that are compiled need one.
  }
  if (!p.scene.set.empty() && !p.sets.count(p.scene.set)) {
    if (objects.count(p.scene.set) || p.models.count(p.scene.set))
      d.error(p.scene.setRange, fmt::format("'{}' is not a set", p.scene.set), DiagCode::WrongKind);
    else
      unknown(d, stdlib, p.scene.setRange, "set", p.scene.set, keys(p.sets));
  }
  if (p.scene.end && p.scene.end < p.scene.start)
    d.error(p.scene.range,
            fmt::format("the scene ends (frame {}) before it starts (frame {})", p.scene.end,
                        p.scene.start),
            DiagCode::FrameOrder);
  else if (p.scene.end && p.scene.end - p.scene.start + 1 > table::kMaxSceneFrames)
    d.error(p.scene.range,
            fmt::format("the scene has {} frames ({}..{}); a scene has at most {} "
                        "(docs/limits.md)",
                        p.scene.end - p.scene.start + 1, p.scene.start, p.scene.end,
                        table::kMaxSceneFrames),
            DiagCode::FrameRange);

  for (auto& [name, m] : p.models)
    for (const auto& part : m.parts)
      if (!materialKnown(part.material))
        unknown(d, stdlib, at(part.materialRange, part.range), "material", part.material,
                keys(p.materials));
  for (const auto& [name, s] : p.sets)
    for (const auto& pl : s.models)
      if (!p.models.count(pl.model))
        unknown(d, stdlib, pl.range, "model", pl.model, keys(p.models));

  auto inScene = [&](const FrameRange& f, const std::string& what) {
    if (!f.range.valid()) return;
    std::string scene = fmt::format("(frames {}..{})", p.scene.start,
                                    p.scene.end ? std::to_string(p.scene.end) : std::string("…"));
    if (f.first < p.scene.start || (p.scene.end && f.last > p.scene.end))
      d.error(f.range,
              f.first == f.last
                  ? fmt::format("{} frame {} is outside the scene {}", what, f.first, scene)
                  : fmt::format("{} frames {}..{} are outside the scene {}", what, f.first, f.last,
                                scene),
              DiagCode::FrameRange);
  };

  std::vector<const Object*> all;
  for (const auto& o : p.objects) all.push_back(&o);
  for (const auto& [name, s] : p.sets)
    for (const auto& l : s.lights) all.push_back(&l);
  for (const Object* op : all) {
    const Object& o = *op;
    if (o.kind == ObjectKind::Cast) {
      if (!p.models.count(o.model))
        unknown(d, stdlib, o.modelRange, "model", o.model, keys(p.models));
      for (const auto& [cycle, poses] : o.cycles) {
        auto where = o.cycleRanges.find(cycle);
        for (size_t i = 0; i < poses.size(); ++i)
          if (!p.models.count(poses[i]) && poses[i] != o.model)
            unknown(d, stdlib, where != o.cycleRanges.end() ? where->second[i] : o.range, "model",
                    poses[i], keys(p.models), fmt::format("in pose cycle '{}'", cycle));
      }
      for (const auto& [from, to] : o.scheme) {
        auto where = o.schemeRanges.find(from);
        SourceRange fromAt = where != o.schemeRanges.end() ? where->second.first : o.range;
        SourceRange toAt = where != o.schemeRanges.end() ? where->second.second : o.range;
        std::string in = fmt::format("in the scheme of '{}'", o.name);
        if (!materialKnown(from))
          unknown(d, stdlib, fromAt, "material", from, keys(p.materials), in);
        if (!materialKnown(to)) unknown(d, stdlib, toAt, "material", to, keys(p.materials), in);
      }
      if (o.cue && o.cut && *o.cut < *o.cue)
        d.error(o.range,
                fmt::format("cast member '{}' is cut (frame {}) before its cue (frame {})", o.name,
                            *o.cut, *o.cue),
                DiagCode::FrameOrder);
    }
    for (const auto& k : o.keys) {
      inScene(k.frames, "keyed");
      if (k.param == Param::Heading && k.heading == HeadingMode::Track) {
        auto it = objects.find(k.target);
        if (it == objects.end())
          unknown(d, stdlib, k.range, "cast member", k.target, objectNames);
        else if (it->second->kind != ObjectKind::Cast)
          d.error(k.range,
                  fmt::format("'{}' is a {}; 'heading track' follows a cast member", k.target,
                              table::kindNoun(it->second->kind)),
                  DiagCode::WrongKind);
        else if (it->second == &o)
          d.error(k.range, fmt::format("'{}' cannot track itself", o.name), DiagCode::WrongKind);
      }
      if (k.param == Param::Pose && !o.cycles.count(k.target)) {
        std::string hint = closestMatch(k.target, keys(o.cycles));
        d.error(at(k.targetRange, k.range),
                fmt::format("'{}' has no pose cycle '{}'{}", o.name, k.target,
                            hint.empty() ? "" : fmt::format("; did you mean '{}'?", hint)),
                DiagCode::UnknownName);
      }
      if (k.param == Param::Colour && !materialKnown(k.target))
        unknown(d, stdlib, at(k.targetRange, k.range), "material", k.target, keys(p.materials));
    }
    for (const auto& [material, where] : o.materialColourRanges)
      if (!materialKnown(material))
        unknown(d, stdlib, at(where.second, where.first), "material", material, keys(p.materials));
    for (const auto& s : o.staggers) inScene(s.frames, "stagger");
    for (const auto& a : o.anticipations) inScene(a.frames, "anticipation");
  }

  std::map<std::string, const Path*> pathOf;
  for (const auto& path : p.paths) {
    auto it = objects.find(path.object);
    if (it == objects.end()) {
      unknown(d, stdlib, path.objectRange, "object", path.object, objectNames);
      continue;
    }
    if (auto [prev, fresh] = pathOf.emplace(path.object, &path); !fresh) {
      d.error(path.objectRange, fmt::format("'{}' already has a path", path.object),
              DiagCode::DuplicatePath);
      d.note(prev->second->objectRange, "first path here");
      continue;
    }
    if (!path.track.empty() && !p.tracks.count(path.track)) {
      if (objects.count(path.track))
        d.error(path.trackRange,
                fmt::format(
                    "'{}' is an object, not a track; to ride its path write 'path {} follows {}'",
                    path.track, path.object, path.track),
                DiagCode::WrongKind);
      else
        unknown(d, stdlib, path.trackRange, "track", path.track, keys(p.tracks));
    }
    if (path.mass && !it->second->mass)
      d.error(at(path.massRange, path.range),
              it->second->kind == ObjectKind::Cast
                  ? fmt::format("the path of '{}' uses the mass facility but '{}' has no mass "
                                "('mass M' in its block)",
                                path.object, path.object)
                  : fmt::format("the mass facility fakes the mass of a cast member; '{}' is a {}",
                                path.object, table::kindNoun(it->second->kind)),
              DiagCode::MissingMass);
    if (path.start)
      inScene(FrameRange{path.start, path.start, at(path.startRange, path.range)},
              "the path's start");
  }
  std::set<std::string> inCycle;
  for (const auto& path : p.paths) {
    if (path.follows.empty()) continue;
    if (!objects.count(path.follows)) {
      unknown(d, stdlib, path.trackRange, "object", path.follows, objectNames);
      continue;
    }
    if (!pathOf.count(path.follows))
      d.error(path.trackRange,
              fmt::format("'{}' follows '{}', which has no path", path.object, path.follows),
              DiagCode::WrongKind);
    // A chain of followers must end at a real path, not loop; a loop is reported
    // once, at the first of its paths.
    if (inCycle.count(path.object)) continue;
    std::string next = path.follows;
    std::vector<std::string> chain = {path.object};
    for (int hops = 0; hops < 10000; ++hops) {
      chain.push_back(next);
      if (next == path.object) {
        std::string how;
        for (size_t i = 0; i + 1 < chain.size(); ++i) {
          how += fmt::format("{}'{}' follows '{}'", i ? ", " : "", chain[i], chain[i + 1]);
          inCycle.insert(chain[i]);
        }
        d.error(path.trackRange,
                fmt::format("'{}' ends up following itself ({})", path.object, how),
                DiagCode::FollowCycle);
        break;
      }
      auto it = pathOf.find(next);
      if (it == pathOf.end() || it->second->follows.empty()) break;
      next = it->second->follows;
    }
  }

  // Shots: cameras only, in order; gaps and overlaps are reported (§4.5).
  std::vector<const Shot*> shots;
  for (const auto& s : p.shots) {
    auto it = objects.find(s.camera);
    if (it == objects.end())
      unknown(d, stdlib, s.range, "camera", s.camera, objectNames);
    else if (it->second->kind != ObjectKind::Camera)
      d.error(s.range,
              fmt::format("'{}' is a {}; a shot needs a camera", s.camera,
                          table::kindNoun(it->second->kind)),
              DiagCode::WrongKind);
    inScene(s.frames, "shot");
    shots.push_back(&s);
  }
  for (size_t i = 1; i < shots.size(); ++i) {
    const auto& a = *shots[i - 1];
    const auto& b = *shots[i];
    if (b.frames.first <= a.frames.last) {
      d.warning(b.frames.range,
                fmt::format("shot '{}' ({}..{}) overlaps the shot before it ({}..{})", b.camera,
                            b.frames.first, b.frames.last, a.frames.first, a.frames.last),
                DiagCode::ShotOverlap);
      d.note(a.frames.range, "the earlier shot");
    } else if (b.frames.first > a.frames.last + 1) {
      d.warning(b.frames.range,
                fmt::format("frames {}..{} are in no shot", a.frames.last + 1, b.frames.first - 1),
                DiagCode::ShotGap);
    }
  }
  for (const auto& w : p.winds)
    if (w.frames) inScene(*w.frames, "wind");
}

const Object* Program::find(const std::string& name) const {
  for (const auto& o : objects)
    if (o.name == name) return &o;
  return nullptr;
}

}  // namespace ctl
