#include "compiler/plan/keyframes.h"

#include <fmt/format.h>

#include <algorithm>
#include <numeric>

namespace ctl {

double Channel::at(int frame) const {
  if (values.empty()) return 0;
  int i = std::clamp(frame - first, 0, int(values.size()) - 1);
  return values[size_t(i)];
}

std::optional<Interp> curveOf(decl::Interp i) {
  switch (i) {
    case decl::Interp::Linear:
      return Interp::Linear;
    case decl::Interp::Faired:
      return Interp::Faired;
    case decl::Interp::Constant:
      return Interp::Constant;
    case decl::Interp::Accelerate:
      return Interp::Accelerate;
    case decl::Interp::Decelerate:
      return Interp::Decelerate;
    case decl::Interp::Gravity:
      return std::nullopt;
  }
  return Interp::Linear;
}

KeyValues scalarKey(const decl::Key& key, double start, double speed, const Gravity& gravity) {
  KeyValues out;
  int frames = key.frames.last - key.frames.first;
  if (auto curve = curveOf(key.interp)) {
    Series s = inbetweens(*curve, start, key.to, frames);
    out.values = std::move(s.values);
    out.error = s.error;
    out.detail = std::string(interpName(*curve));
    return out;
  }
  if (frames == 0) {  // a single frame takes the value, whatever the curve
    out.values = {key.to};
    out.detail = "gravity";
    return out;
  }
  // §5.3.4: s = ut + at²/2 with a = g(1 − ar), never solved.
  GravityPath p = key.gravityThrow ? gravityThrow(start, key.to, frames, gravity)
                                   : gravityFall(start, key.to, frames, speed, gravity);
  out.error = p.error;
  out.values = std::move(p.heights);
  out.detail = key.gravityThrow ? "gravity throw" : "gravity fall";
  if (!key.gravityThrow && p.ok() && p.impactFrame < 0) {
    out.warning = fmt::format(
        "the fall reaches only height {:.3f} by frame {}, not {:.3f}: give it more frames, or "
        "'throw' to meet the height",
        out.values.back(), key.frames.last, std::max(key.to, gravity.ground));
    out.warningCode = DiagCode::FallTooShort;
  } else if (!key.gravityThrow && p.ok() && p.impactFrame < frames) {
    out.detail += fmt::format(", lands at frame {}", key.frames.first + p.impactFrame);
  }
  return out;
}

Channel planChannel(int first, int last, const Initial& initial,
                    const std::vector<const decl::Key*>& keys, const KeyFill& fill,
                    Diagnostics& diags) {
  Channel c;
  c.first = first;
  size_t n = size_t(std::max(0, last - first + 1));
  c.values.assign(n, initial.value);
  c.origins.assign(n, Origin{});
  std::vector<bool> set(n, false);

  std::vector<size_t> order(keys.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return keys[a]->frames.first < keys[b]->frames.first;
  });

  const decl::Key* previous = nullptr;
  for (size_t i : order) {
    const decl::Key& k = *keys[i];
    if (previous && k.frames.first < previous->frames.last) {
      diags.warning(
          k.range,
          fmt::format("this key (frames {}..{}) overlaps the one before it (frames {}..{}); "
                      "it takes over from frame {}",
                      k.frames.first, k.frames.last, previous->frames.first, previous->frames.last,
                      k.frames.first),
          DiagCode::OverlappingKeys);
      diags.note(previous->range, "the earlier key");
    }
    previous = &k;
    int a = k.frames.first - first;
    if (a < 0 || a >= int(n)) continue;  // outside the scene: resolve reported it

    // SPEC §7: the existing value, else the nearest preceding key, else the declared value.
    Origin o;
    double start = initial.value;
    if (k.from) {
      start = *k.from;
      o.start = Start::Explicit;
    } else if (set[size_t(a)]) {
      start = c.values[size_t(a)];
      o.start = Start::Existing;
      o.startAt = c.origins[size_t(a)].at;
      o.startFrame = k.frames.first;
    } else {
      int p = a - 1;
      while (p >= 0 && !set[size_t(p)]) --p;
      if (p >= 0) {
        start = c.values[size_t(p)];
        o.start = Start::Preceding;
        o.startAt = c.origins[size_t(p)].at;
        o.startFrame = first + p;
      } else {
        o.start = initial.declared.valid() ? Start::Declared : Start::Default;
        o.startAt = initial.declared;
      }
    }
    // The speed carried in: the last step of the motion already planned through frame a.
    double speed = o.start == Start::Existing && a > 0 && set[size_t(a - 1)]
                       ? c.values[size_t(a)] - c.values[size_t(a - 1)]
                       : 0.0;

    KeyValues kv = fill(k, start, speed);
    if (!kv.error.empty()) {
      diags.error(k.range, kv.error, DiagCode::BadKey);
      continue;
    }
    if (!kv.warning.empty()) diags.warning(k.range, kv.warning, kv.warningCode);
    int span = k.frames.last - k.frames.first;
    std::string range = span ? fmt::format("frames {}..{}", k.frames.first, k.frames.last)
                             : fmt::format("frame {}", k.frames.first);
    for (size_t j = 0; j < kv.values.size() && a + int(j) < int(n); ++j) {
      size_t f = size_t(a) + j;
      Origin fo = o;
      fo.at = k.range;
      bool end = int(j) == span;
      fo.source = kv.direct || end ? Source::Keyed : Source::Interpolated;
      if (kv.direct || end) fo.start = Start::None;
      fo.detail = kv.detail.empty() ? range : fmt::format("{}, {}", kv.detail, range);
      c.values[f] = kv.values[j];
      c.origins[f] = std::move(fo);
      set[f] = true;
    }
  }

  // Held after a key; the declared value (or the default) before the first.
  int lastSet = -1;
  for (size_t f = 0; f < n; ++f) {
    if (set[f]) {
      lastSet = int(f);
      continue;
    }
    Origin o;
    if (lastSet >= 0) {
      c.values[f] = c.values[size_t(lastSet)];
      o.source = Source::Held;
      o.at = c.origins[size_t(lastSet)].at;
      o.detail = fmt::format("since frame {}", first + lastSet);
    } else {
      o.source = initial.declared.valid() ? Source::Declared : Source::Default;
      o.at = initial.declared;
    }
    c.origins[f] = std::move(o);
  }
  return c;
}

}  // namespace ctl
