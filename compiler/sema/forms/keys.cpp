#include "compiler/sema/forms/keys.h"

#include <fmt/format.h>

#include <cmath>

namespace ctl::forms {
using namespace decl;

std::optional<Interp> interpWord(Args& a) {
  static const std::vector<std::pair<const char*, Interp>> words = {
      {"linear", Interp::Linear},         {"faired", Interp::Faired},
      {"gravity", Interp::Gravity},       {"constant", Interp::Constant},
      {"accelerate", Interp::Accelerate}, {"decelerate", Interp::Decelerate}};
  for (auto [w, i] : words)
    if (a.acceptWord(w)) return i;
  return {};
}

bool keyFrames(Args& a, Key& k) {
  if (a.acceptWord("frames") || a.acceptWord("frame")) {
    if (auto f = a.frames()) {
      k.frames = *f;
      return true;
    }
    return false;
  }
  if (a.failMisspelt()) return false;  // `frams 1..20`
  a.fail(a.here(),
         fmt::format("'{}' needs the frames it applies to: add 'frames A..B' or 'frame N'",
                     a.stmt().head),
         DiagCode::MissingFrames);
  return false;
}

ReadFn angleIn(const char* what, double lo, double hi) {
  return [what, lo, hi](Args& a) -> std::optional<double> {
    const auto* v = a.peek();
    auto x = a.angle(what);
    if (x && (*x < lo || *x > hi)) {
      const ast::Value& unit = v[1];  // angle() took the number and its unit
      a.fail(v->range,
             fmt::format("{} must be between {}deg and {}deg, not {}{}", what, lo, hi, v->text,
                         unit.text),
             DiagCode::OutOfRange);
      return {};
    }
    return x;
  };
}

ReadFn anyAngle(const char* what) {
  return [what](Args& a) { return a.angle(what); };
}

ReadFn numberIn(const char* what, double lo, double hi) {
  return [what, lo, hi](Args& a) { return a.numberIn(what, lo, hi); };
}

void scalarParam(Args& a, Object& obj, Param p, const ReadFn& read, Interp defaultInterp,
                 double* initial) {
  Key k;
  k.param = p;
  k.range = a.stmt().range;
  auto first = read(a);
  if (!first) return;
  bool arrow = a.acceptArrow();
  if (arrow) {
    auto second = read(a);
    if (!second) return;
    k.from = *first;
    k.to = *second;
  } else {
    k.to = *first;
  }
  auto interp = interpWord(a);
  bool thrown = !interp && a.acceptWord("throw");
  if (thrown) interp = Interp::Gravity;
  if (interp == Interp::Gravity && p != Param::Height) {
    a.fail(a.stmt().values[0].range,
           fmt::format("'{}' cannot use gravity: gravity and throw move a height", a.stmt().head));
    return;
  }
  bool keyed = a.peekWord("frames") || a.peekWord("frame");
  if (!keyed && !arrow && !interp && initial) {
    a.finish();
    if (a.ok()) {
      *initial = k.to;
      obj.declared[p] = k.range;
    }
    return;
  }
  k.interp = interp ? *interp : defaultInterp;
  k.interpGiven = interp.has_value();
  k.gravityThrow = thrown;
  if (!keyFrames(a, k)) return;
  a.finish();
  if (a.ok()) obj.keys.push_back(k);
}

namespace {

void headingParam(Args& a, Object& obj) {
  Key k;
  k.param = Param::Heading;
  k.range = a.stmt().range;
  if (a.peekNumber()) {  // heading 30deg: the initial heading, or a pan when keyed
    auto v = a.angle("a heading");
    if (!v) return;
    if (!a.peekWord("frames") && !a.peekWord("frame") && !a.peek()) {
      obj.heading = *v;
      obj.declared[Param::Heading] = k.range;
      return;
    }
    k.heading = HeadingMode::Pan;
    k.to = *v;
    if (a.acceptArrow()) {  // heading 0deg -> 90deg: a pan with its start given
      auto w = a.angle("a heading");
      if (!w) return;
      k.from = *v;
      k.to = *w;
    }
  } else {
    auto mode = a.oneOf({"fixed", "point", "track", "revolve", "tangent", "pan"}, "a heading mode");
    if (!mode) return;
    if (*mode == "fixed" || *mode == "pan") {
      k.heading = *mode == "fixed" ? HeadingMode::Fixed : HeadingMode::Pan;
      auto v = a.angle("a heading");
      if (!v) return;
      k.to = *v;
      if (a.peek() && a.peek()->kind == K::Arrow) {
        if (*mode == "fixed") {
          a.fail(a.peek()->range,
                 "'heading fixed' holds one heading; to turn from one to another write "
                 "'heading A -> B frames …' ('pan' is implied)");
          return;
        }
        a.acceptArrow();  // heading pan 0deg -> 90deg: the same as heading 0deg -> 90deg
        auto w = a.angle("a heading");
        if (!w) return;
        k.from = *v;
        k.to = *w;
      }
    } else if (*mode == "point") {
      k.heading = HeadingMode::Point;
      auto p = a.vec2("the point to aim at");
      if (!p) return;
      k.point = *p;
    } else if (*mode == "track") {
      k.heading = HeadingMode::Track;
      k.range = a.here();
      auto t = a.word("the cast member to follow");
      if (!t) return;
      k.target = *t;
    } else if (*mode == "revolve") {
      k.heading = HeadingMode::Revolve;
      auto v = a.angle("the angle to turn through");
      if (!v) return;
      k.to = *v;
      auto dir = a.oneOf({"clockwise", "anticlockwise"}, "a direction");
      if (!dir) return;
      k.clockwise = *dir == "clockwise";
    } else {
      k.heading = HeadingMode::Tangent;
      if (a.acceptWord("offset")) {
        auto v = a.angle("the offset from the tangent");
        if (!v) return;
        k.offset = *v;
      }
    }
  }
  auto interp = interpWord(a);
  k.interp = interp ? *interp : Interp::Linear;
  k.interpGiven = interp.has_value();
  if (!keyFrames(a, k)) return;
  a.finish();
  if (a.ok()) obj.keys.push_back(k);
}

void stagger(Args& a, Object& obj, bool camera) {
  Stagger st;
  st.range = a.stmt().range;
  if (a.acceptWord("view")) {
    if (!camera) {
      a.fail(a.stmt().values[0].range,
             "'stagger view' shakes a camera's view point; this is not a camera");
      return;
    }
    st.view = true;
  } else if (camera) {
    st.view = true;  // a camera staggers its view point
  }
  auto n = a.integer("the number of swings", 1, 1000);
  if (!n) return;
  st.swings = *n;
  if (!a.acceptWord("swings") && !a.acceptWord("swing")) {
    a.fail(a.here(), "'stagger' expects 'swings' after the number of swings",
           DiagCode::MissingValue);
    return;
  }
  auto ang = angleIn("the swing angle", 0, 90)(a);
  if (!ang) return;
  st.angle = *ang;
  if (a.acceptWord("about")) {
    if (a.peek() && a.peek()->kind == K::Vector) {
      const auto* v = a.peek();
      auto ax = a.vec3("an axis");
      if (!ax) return;
      double len = std::sqrt((*ax)[0] * (*ax)[0] + (*ax)[1] * (*ax)[1] + (*ax)[2] * (*ax)[2]);
      if (len < 1e-12) {
        a.fail(v->range, "an axis cannot be (0, 0, 0)");
        return;
      }
      st.axis = {(*ax)[0] / len, (*ax)[1] / len, (*ax)[2] / len};
    } else {
      auto ax = a.oneOf({"x", "y", "z"}, "an axis");
      if (!ax) return;
      st.axis = *ax == "x" ? Vec3{1, 0, 0} : *ax == "y" ? Vec3{0, 1, 0} : Vec3{0, 0, 1};
    }
  }
  if (a.acceptWord("decay")) {
    auto d = a.oneOf({"linear", "exponential"}, "a decay");
    if (!d) return;
    st.exponential = *d == "exponential";
  }
  Key k;
  if (!keyFrames(a, k)) return;
  st.frames = k.frames;
  a.finish();
  if (a.ok()) obj.staggers.push_back(st);
}

}  // namespace

Form atForm(Object& obj) {
  return {"at", kOnce, "at (x, y, z)", "the starting position", [&obj](auto&, Args& a) {
            if (auto v = a.vec3("a position")) {
              obj.position = *v;
              obj.declared[Param::Position] = obj.declared[Param::Height] = a.stmt().range;
            }
            // A position is never keyed (§3.3: things move along tracks); say what to write.
            if (const auto* arrow = a.peek(); arrow && a.acceptArrow()) {
              a.fail(arrow->range,
                     "'at' places the object once; a position is not keyed: to move it, draw a "
                     "track and give it a path ('path NAME on TRACK { … }'), or key 'height'");
              return;
            }
            a.finish();
          }};
}

Form heightForm(Object& obj) {
  return {"height", 0, "height H [-> H] [linear|faired|gravity|constant|…] frames A..B",
          "the height above the ground plane; keyed, it rises, falls or is thrown (§4.2.1)",
          [&obj](auto&, Args& a) {
            scalarParam(a, obj, Param::Height, numberIn("height", -1e6, 1e6), Interp::Linear,
                        &obj.position[1]);
          }};
}

Form tiltForm(Object& obj) {
  return {"tilt", 0, "tilt ANGLE [-> ANGLE] [interpolation] frames A..B",
          "the angle up or down from level (§4.2.2)", [&obj](auto&, Args& a) {
            scalarParam(a, obj, Param::Tilt, angleIn("tilt", -90, 90), Interp::Linear, &obj.tilt);
          }};
}

Form headingForm(Object& obj) {
  return {
      "heading", 0,
      "heading ANGLE [-> ANGLE] | heading fixed ANGLE | heading pan ANGLE [-> ANGLE] | point (x, "
      "z) | track CAST | revolve ANGLE clockwise|anticlockwise | tangent [offset ANGLE] … "
      "frames A..B",
      "the direction faced on the ground plane, or how it turns (§4.2.2)",
      [&obj](auto&, Args& a) { headingParam(a, obj); }};
}

Form staggerForm(Object& obj, bool camera) {
  return {"stagger", 0,
          "stagger [view] N swings ANGLE [about x|y|z|(x, y, z)] [decay linear|exponential] frames "
          "A..B",
          camera ? "shakes the camera's view point: N swings of a dying angle (§5.4.3 v)"
                 : "shakes the member: N swings of a dying angle about an axis (§5.3.3)",
          [&obj, camera](auto&, Args& a) { stagger(a, obj, camera); }};
}

}  // namespace ctl::forms
