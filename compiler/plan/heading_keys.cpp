#include "compiler/plan/heading_keys.h"

#include <fmt/format.h>

#include "compiler/motion/heading.h"

namespace ctl {
namespace {

std::string number(double v) {
  std::string s = fmt::format("{:.3f}", v);
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  return s == "-0" ? "0" : s;
}

// Every frame from `at`, kept near the one before; a frame with no answer keeps the last.
template <class Fn>
KeyValues perFrame(const decl::Key& key, double start, Fn at) {
  KeyValues out;
  out.direct = true;
  double previous = start;
  for (int f = key.frames.first; f <= key.frames.last; ++f) {
    std::optional<double> h = at(f);
    if (h) previous = unwrapNear(*h, previous);
    out.values.push_back(previous);
  }
  return out;
}

}  // namespace

KeyValues headingKey(const decl::Key& key, double start, const HeadingContext& ctx) {
  int frames = key.frames.last - key.frames.first;
  auto curve = [&](Interp fallback) {
    auto c = key.interpGiven ? curveOf(key.interp) : std::optional<Interp>(fallback);
    return c.value_or(fallback);
  };
  KeyValues out;
  if (key.interpGiven && key.interp == decl::Interp::Gravity) {
    out.error = "gravity in-betweens are for height (§5.3.4), not heading";
    return out;
  }
  switch (key.heading) {
    case decl::HeadingMode::Fixed: {  // §4.2.2: a constant angle from the default heading
      out.direct = true;
      out.values.assign(size_t(frames) + 1, unwrapNear(key.to, start));
      out.detail = fmt::format("fixed {}deg", number(key.to));
      return out;
    }
    case decl::HeadingMode::Pan: {  // §4.2.2: from its heading to a new one
      Interp c = curve(Interp::Faired);
      Series s = pan(start, key.to, frames, PanWay::Shortest, c);
      out.values = std::move(s.values);
      out.error = s.error;
      out.detail = fmt::format("pan to {}deg, {}", number(key.to), interpName(c));
      return out;
    }
    case decl::HeadingMode::Revolve: {  // §4.2.2: through an angle, either way
      Interp c = curve(Interp::Linear);
      Series s =
          revolve(start, key.to, key.clockwise ? Turn::Clockwise : Turn::Anticlockwise, frames, c);
      out.values = std::move(s.values);
      out.error = s.error;
      out.detail = fmt::format("revolve {}deg {}, {}", number(key.to),
                               key.clockwise ? "clockwise" : "anticlockwise", interpName(c));
      return out;
    }
    case decl::HeadingMode::Point: {  // §4.2.2: aim at an xz point from every frame location
      glm::dvec2 p{key.point[0], key.point[1]};
      out = perFrame(key, start, [&](int f) { return headingToward(ctx.position(f), p); });
      out.detail = fmt::format("point ({}, {})", number(p.x), number(p.y));
      return out;
    }
    case decl::HeadingMode::Track: {  // §4.2.2: centred on a cast member at each frame
      out = perFrame(key, start, [&](int f) -> std::optional<double> {
        auto t = ctx.target(key.target, f);
        if (!t) return std::nullopt;
        return headingToward(ctx.position(f), *t);
      });
      out.detail = fmt::format("track {}", key.target);
      return out;
    }
    case decl::HeadingMode::Tangent: {  // §4.2.2: the path tangent, at a fixed offset
      if (!ctx.tangent(key.frames.first)) {
        out.error = "'heading tangent' follows the object's path, and it has none";
        return out;
      }
      out = perFrame(key, start, [&](int f) -> std::optional<double> {
        auto t = ctx.tangent(f);
        if (!t) return std::nullopt;
        return *t + key.offset;
      });
      out.detail = key.offset ? fmt::format("tangent + {}deg", number(key.offset)) : "tangent";
      return out;
    }
  }
  return out;
}

}  // namespace ctl
