#include "compiler/resolve.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>

#include "compiler/spelling.h"

namespace ctl {
using namespace decl;
namespace {

const char* kindName(ObjectKind k) {
  switch (k) {
    case ObjectKind::Camera: return "camera";
    case ObjectKind::Cast: return "cast member";
    case ObjectKind::Light: return "light";
  }
  return "object";
}

template <class Map>
std::vector<std::string> keys(const Map& m) {
  std::vector<std::string> out;
  for (const auto& [k, v] : m) out.push_back(k);
  return out;
}

void unknown(Diagnostics& d, const SourceRange& at, const std::string& what, const std::string& name,
             const std::vector<std::string>& candidates) {
  std::string hint = closestMatch(name, candidates);
  d.error(at,
          fmt::format("unknown {} '{}'{}", what, name, hint.empty() ? "" : fmt::format("; did you mean '{}'?", hint)),
          "unknown-name");
}

}  // namespace

void resolve(Program& p, Diagnostics& d) {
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
      d.error(p.scene.setRange, fmt::format("'{}' is not a set", p.scene.set), "wrong-kind");
    else
      unknown(d, p.scene.setRange, "set", p.scene.set, keys(p.sets));
  }
  if (p.scene.end && p.scene.end < p.scene.start)
    d.error(p.scene.range, fmt::format("the scene ends (frame {}) before it starts (frame {})", p.scene.end, p.scene.start),
            "frame-order");

  for (auto& [name, m] : p.models)
    for (const auto& part : m.parts)
      if (!materialKnown(part.material))
        unknown(d, part.range, "material", part.material, keys(p.materials));
  for (const auto& [name, s] : p.sets)
    for (const auto& pl : s.models)
      if (!p.models.count(pl.model)) unknown(d, pl.range, "model", pl.model, keys(p.models));

  auto inScene = [&](const FrameRange& f, const std::string& what) {
    if (!f.range.valid()) return;
    if (f.first < p.scene.start || (p.scene.end && f.last > p.scene.end))
      d.error(f.range,
              fmt::format("{} frames {}..{} are outside the scene (frames {}..{})", what, f.first, f.last,
                          p.scene.start, p.scene.end ? std::to_string(p.scene.end) : std::string("…")),
              "frame-range");
  };

  std::vector<const Object*> all;
  for (const auto& o : p.objects) all.push_back(&o);
  for (const auto& [name, s] : p.sets)
    for (const auto& l : s.lights) all.push_back(&l);
  for (const Object* op : all) {
    const Object& o = *op;
    if (o.kind == ObjectKind::Cast) {
      if (!p.models.count(o.model)) unknown(d, o.modelRange, "model", o.model, keys(p.models));
      for (const auto& [cycle, poses] : o.cycles)
        for (const auto& m : poses)
          if (!p.models.count(m) && m != o.model) unknown(d, o.range, fmt::format("model (in pose cycle '{}')", cycle), m, keys(p.models));
      for (const auto& [from, to] : o.scheme) {
        if (!materialKnown(from)) unknown(d, o.range, "material (in a scheme)", from, keys(p.materials));
        if (!materialKnown(to)) unknown(d, o.range, "material (in a scheme)", to, keys(p.materials));
      }
      if (o.cue && o.cut && *o.cut < *o.cue)
        d.error(o.range, fmt::format("cast member '{}' is cut (frame {}) before its cue (frame {})", o.name, *o.cut, *o.cue),
                "frame-order");
    }
    for (const auto& k : o.keys) {
      inScene(k.frames, "keyed");
      if (k.param == Param::Heading && k.heading == HeadingMode::Track) {
        auto it = objects.find(k.target);
        if (it == objects.end())
          unknown(d, k.range, "cast member", k.target, objectNames);
        else if (it->second->kind != ObjectKind::Cast)
          d.error(k.range,
                  fmt::format("'{}' is a {}; 'heading track' follows a cast member", k.target, kindName(it->second->kind)),
                  "wrong-kind");
        else if (it->second == &o)
          d.error(k.range, fmt::format("'{}' cannot track itself", o.name), "wrong-kind");
      }
      if (k.param == Param::Pose && !o.cycles.count(k.target))
        unknown(d, k.range, fmt::format("pose cycle (of '{}')", o.name), k.target, keys(o.cycles));
      if (k.param == Param::Color && !materialKnown(k.target))
        unknown(d, k.range, "material", k.target, keys(p.materials));
    }
    for (const auto& s : o.staggers) inScene(s.frames, "stagger");
    for (const auto& a : o.anticipations) inScene(a.frames, "anticipation");
  }

  std::map<std::string, const Path*> pathOf;
  for (const auto& path : p.paths) {
    auto it = objects.find(path.object);
    if (it == objects.end()) {
      unknown(d, path.objectRange, "object", path.object, objectNames);
      continue;
    }
    if (auto [prev, fresh] = pathOf.emplace(path.object, &path); !fresh) {
      d.error(path.range, fmt::format("'{}' already has a path", path.object), "duplicate-path");
      d.note(prev->second->range, "first path here");
      continue;
    }
    if (!path.track.empty() && !p.tracks.count(path.track)) {
      if (objects.count(path.track))
        d.error(path.trackRange,
                fmt::format("'{}' is an object, not a track; to ride its path write 'path {} follows {}'", path.track,
                            path.object, path.track),
                "wrong-kind");
      else
        unknown(d, path.trackRange, "track", path.track, keys(p.tracks));
    }
    if (path.mass && !it->second->mass)
      d.error(path.range,
              it->second->kind == ObjectKind::Cast
                  ? fmt::format("the path of '{}' uses the mass facility but '{}' has no mass ('mass M' in its block)",
                                path.object, path.object)
                  : fmt::format("the mass facility fakes the mass of a cast member; '{}' is a {}", path.object,
                                kindName(it->second->kind)),
              "missing-mass");
    if (path.start) inScene(FrameRange{path.start, path.start, path.range}, "path start");
  }
  for (const auto& path : p.paths) {
    if (path.follows.empty()) continue;
    if (!objects.count(path.follows)) {
      unknown(d, path.trackRange, "object", path.follows, objectNames);
      continue;
    }
    if (!pathOf.count(path.follows))
      d.error(path.range, fmt::format("'{}' follows '{}', which has no path", path.object, path.follows),
              "wrong-kind");
    // A chain of followers must end at a real path, not loop.
    std::string at = path.follows;
    for (int hops = 0; hops < 10000; ++hops) {
      auto it = pathOf.find(at);
      if (it == pathOf.end() || it->second->follows.empty()) break;
      at = it->second->follows;
      if (at == path.object) {
        d.error(path.range, fmt::format("'{}' ends up following itself", path.object), "follow-cycle");
        break;
      }
    }
  }

  // Shots: cameras only, in order; gaps and overlaps are reported (§4.5).
  std::vector<const Shot*> shots;
  for (const auto& s : p.shots) {
    auto it = objects.find(s.camera);
    if (it == objects.end())
      unknown(d, s.range, "camera", s.camera, objectNames);
    else if (it->second->kind != ObjectKind::Camera)
      d.error(s.range, fmt::format("'{}' is a {}; a shot needs a camera", s.camera, kindName(it->second->kind)),
              "wrong-kind");
    inScene(s.frames, "shot");
    shots.push_back(&s);
  }
  for (size_t i = 1; i < shots.size(); ++i) {
    const auto& a = *shots[i - 1];
    const auto& b = *shots[i];
    if (b.frames.first <= a.frames.last) {
      d.warning(b.frames.range,
                fmt::format("shot '{}' ({}..{}) overlaps the shot before it ({}..{})", b.camera, b.frames.first,
                            b.frames.last, a.frames.first, a.frames.last),
                "shot-overlap");
      d.note(a.frames.range, "the earlier shot");
    } else if (b.frames.first > a.frames.last + 1) {
      d.warning(b.frames.range,
                fmt::format("frames {}..{} are in no shot", a.frames.last + 1, b.frames.first - 1), "shot-gap");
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
