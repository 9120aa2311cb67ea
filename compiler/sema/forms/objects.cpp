// Cameras, cast members and lights: the objects that move, with their keyed
// parameters (keys.h).
#include <fmt/format.h>

#include <cmath>

#include "compiler/sema/forms/keys.h"

namespace ctl::forms {
using namespace decl;

void cameraForm(const ast::Stmt& s, Args& a, FormContext& ctx) {
  Object obj;
  obj.kind = ObjectKind::Camera;
  obj.range = a.here();
  auto name = a.word("a camera name");
  a.finish("camera NAME { … }");
  if (!name) return;
  obj.name = *name;
  dispatch(s.block.get(), fmt::format("camera '{}'", obj.name),
           {
               atForm(obj),
               heightForm(obj),
               headingForm(obj),
               tiltForm(obj),
               {"lens", kOnce,
                [&](auto&, Args& a) {
                  if (auto v = angleIn("lens angle", 10, 170)(a)) {
                    obj.lens = *v;
                    obj.declared[Param::Zoom] = a.stmt().range;
                  }
                  a.finish("lens ANGLE");
                }},
               {"zoom", 0,
                [&](auto&, Args& a) {
                  scalarParam(a, obj, Param::Zoom, angleIn("lens angle", 10, 170), Interp::Faired,
                              &obj.lens, "zoom ANGLE [-> ANGLE] [interpolation] frames A..B");
                }},
               {"screen", 0,
                [&](auto&, Args& a) {
                  scalarParam(a, obj, Param::Screen, anyAngle("screen rotation"), Interp::Faired,
                              &obj.screen, "screen ANGLE [-> ANGLE] [interpolation] frames A..B");
                }},
               {"stagger", 0, [&](auto&, Args& a) { staggerForm(a, obj, true); }},
           },
           ctx);
  if (define(ctx, obj.name, "camera", obj.range)) ctx.program.objects.push_back(std::move(obj));
}

void castForm(const ast::Stmt& s, Args& a, FormContext& ctx) {
  Object obj;
  obj.kind = ObjectKind::Cast;
  obj.name = s.binding;
  obj.range = s.bindingRange;
  if (obj.name.empty()) {
    a.fail(s.headRange, "'cast' needs a name and a model: write 'cast NAME = MODEL'",
           DiagCode::MissingName);
    return;
  }
  obj.modelRange = a.here();
  auto model = a.word("the cast member's model");
  a.finish("cast NAME = MODEL { … }");
  if (!model) return;
  obj.model = *model;
  dispatch(s.block.get(), fmt::format("cast member '{}'", obj.name),
           {
               atForm(obj),
               heightForm(obj),
               headingForm(obj),
               tiltForm(obj),
               {"pivot", kOnce,
                [&](auto&, Args& a) {
                  if (auto v = a.vec3("a centre of rotation")) obj.pivot = *v;
                  a.finish("pivot (x, y, z)");
                }},
               {"scale", 0,
                [&](auto&, Args& a) {
                  scalarParam(a, obj, Param::Scale, numberIn("scale", 1e-6, 1e6), Interp::Linear,
                              &obj.scale, "scale S [-> S] [interpolation] frames A..B");
                }},
               {"squash", 0,
                [&](auto&, Args& a) {
                  scalarParam(a, obj, Param::Squash, numberIn("stretch factor", 0.05, 20),
                              Interp::Faired, nullptr,
                              "squash FACTOR [-> FACTOR] [interpolation] frames A..B");
                }},
               {"mass", kOnce,
                [&](auto&, Args& a) {
                  const auto* v = a.peek();
                  auto m = a.number("a mass");
                  if (m && *m <= 0) {
                    a.fail(v->range, fmt::format("mass must be greater than 0, not {}", v->text),
                           DiagCode::OutOfRange);
                    return;
                  }
                  if (m) obj.mass = *m;
                  a.finish("mass M");
                }},
               {"air_resistance", kOnce,
                [&](auto&, Args& a) {
                  if (auto v = a.numberIn("air resistance", 0, 1)) obj.airResistance = *v;
                  a.finish("air_resistance 0..1");
                }},
               {"cycle", kBinding,
                [&](const ast::Stmt& st, Args& a) {
                  std::vector<std::string> poses;
                  std::vector<SourceRange> where;
                  while (a.ok() && !a.done()) {
                    where.push_back(a.here());
                    if (auto w = a.word("the name of a pose model")) poses.push_back(*w);
                  }
                  if (poses.empty())
                    a.fail(a.here(), "a pose cycle names one or more models",
                           DiagCode::MissingValue);
                  if (!a.ok()) return;
                  if (obj.cycles.count(st.binding)) {
                    a.fail(st.bindingRange,
                           fmt::format("pose cycle '{}' is already defined", st.binding),
                           DiagCode::DuplicateName);
                    return;
                  }
                  if (obj.cycle.empty()) obj.cycle = st.binding;
                  obj.cycles[st.binding] = poses;
                  obj.cycleRanges[st.binding] = where;
                }},
               {"scheme", kBinding,
                [&](const ast::Stmt& st, Args& a) {
                  SourceRange to = a.here();
                  auto m = a.word("the material to use instead");
                  a.finish("scheme MATERIAL = MATERIAL");
                  if (m) {
                    obj.scheme[st.binding] = *m;
                    obj.schemeRanges[st.binding] = {st.bindingRange, to};
                  }
                }},
               {"cue", kOnce,
                [&](auto&, Args& a) {
                  if (auto f = a.integer("the cue (entry) frame", -10000000, 10000000))
                    obj.cue = *f;
                  a.finish("cue FRAME");
                }},
               {"cut", kOnce,
                [&](auto&, Args& a) {
                  if (auto f = a.integer("the cut (exit) frame", -10000000, 10000000)) obj.cut = *f;
                  a.finish("cut FRAME");
                }},
               {"pose", 0,
                [&](auto&, Args& a) {
                  Key k;
                  k.param = Param::Pose;
                  k.range = a.stmt().range;
                  k.targetRange = a.here();
                  auto c = a.word("the name of a pose cycle");
                  if (!c) return;
                  k.target = *c;
                  if (!keyFrames(a, k)) return;
                  a.finish("pose CYCLE frames A..B");
                  if (a.ok()) obj.keys.push_back(k);
                }},
               {"color", 0,
                [&](auto&, Args& a) {
                  Key k;
                  k.param = Param::Colour;
                  k.range = a.stmt().range;
                  k.targetRange = a.here();
                  auto m = a.word("the material whose colour changes");
                  if (!m) return;
                  k.target = *m;
                  auto c1 = a.rgb("a colour");
                  if (!c1) return;
                  k.vec = *c1;
                  const char* usage =
                      "color MATERIAL (r, g, b) [-> (r, g, b)] [interpolation] frames A..B";
                  bool arrow = a.acceptArrow();
                  if (arrow) {
                    auto c2 = a.rgb("a colour");
                    if (!c2) return;
                    k.fromVec = *c1;
                    k.vec = *c2;
                  }
                  auto interp = interpWord(a);
                  // Without frames: the starting colour, as `height 2` is the starting height.
                  if (!arrow && !interp && !a.peekWord("frames") && !a.peekWord("frame")) {
                    a.finish(usage);
                    if (a.ok()) {
                      obj.materialColours[k.target] = k.vec;
                      obj.materialColourRanges[k.target] = {k.range, k.targetRange};
                    }
                    return;
                  }
                  k.interp = interp ? *interp : Interp::Linear;
                  if (!keyFrames(a, k)) return;
                  a.finish(usage);
                  if (a.ok()) obj.keys.push_back(k);
                }},
               {"stagger", 0, [&](auto&, Args& a) { staggerForm(a, obj, false); }},
               {"anticipate", 0,
                [&](auto&, Args& a) {
                  Anticipation an;
                  an.range = a.stmt().range;
                  auto d = a.numberIn("the wind-up distance", 0, 1e6);
                  if (!d) return;
                  an.distance = *d;
                  Key k;
                  if (!keyFrames(a, k)) return;
                  an.frames = k.frames;
                  a.finish("anticipate DISTANCE frames A..B");
                  if (a.ok()) obj.anticipations.push_back(an);
                }},
           },
           ctx);
  if (obj.cycles.empty()) obj.cycles["default"] = {obj.model};
  if (obj.cycle.empty()) obj.cycle = obj.cycles.begin()->first;
  if (define(ctx, obj.name, "cast member", obj.range))
    ctx.program.objects.push_back(std::move(obj));
}

std::optional<Object> lightForm(const ast::Stmt& s, Args& a, FormContext& ctx) {
  Object obj;
  obj.kind = ObjectKind::Light;
  obj.name = s.binding;
  obj.range = s.bindingRange;
  if (obj.name.empty()) {
    a.fail(s.headRange, "'light' needs a name and a type: write 'light NAME = point|infinite|spot'",
           DiagCode::MissingName);
    return {};
  }
  auto type = a.oneOf(table::lightTypeWords(), "a light type");
  a.finish("light NAME = point|infinite|spot { … }");
  if (!type) return {};
  obj.lightType = *table::lightTypeNamed(*type);
  bool directional = obj.lightType != LightType::Point;
  std::vector<Form> forms = {
      atForm(obj),
      {"color", kOnce,
       [&](auto&, Args& a) {
         if (auto c = a.rgb("a colour")) obj.colour = *c;
         a.finish("color (r, g, b)");
       }},
      {"intensity", 0,
       [&](auto&, Args& a) {
         scalarParam(a, obj, Param::Intensity, numberIn("intensity", 0, 1), Interp::Linear,
                     &obj.intensity, "intensity I [-> I] [interpolation] frames A..B");
       }},
      {"fade", 0,
       [&](auto&, Args& a) {
         Key k;
         k.param = Param::Intensity;
         k.range = a.stmt().range;
         auto dir = a.oneOf({"in", "out"}, "a direction");
         if (!dir) return;
         if (*dir == "in") {
           k.fadeIn = true;
           k.from = 0;
           k.to = -1;  // up to the light's own intensity, filled in below
         } else {
           k.to = 0;
         }
         auto interp = interpWord(a);
         k.interp = interp ? *interp : Interp::Linear;
         if (!keyFrames(a, k)) return;
         a.finish("fade in|out [interpolation] frames A..B");
         if (a.ok()) obj.keys.push_back(k);
       }},
  };
  if (directional) {
    forms.push_back({"direction", kOnce, [&](auto&, Args& a) {
                       const auto* v = a.peek();
                       auto d = a.vec3("a direction");
                       if (!d) return;
                       if (std::fabs((*d)[0]) + std::fabs((*d)[1]) + std::fabs((*d)[2]) < 1e-12) {
                         a.fail(v->range, "a direction cannot be (0, 0, 0)");
                         return;
                       }
                       obj.direction = *d;
                       a.finish("direction (x, y, z)");
                     }});
  }
  if (obj.lightType == LightType::Spot) {
    forms.push_back(headingForm(obj));
    forms.push_back(tiltForm(obj));
    forms.push_back({"angle", kOnce, [&](auto&, Args& a) {
                       if (auto v = angleIn("spot angle", 1, 179)(a)) obj.spotAngle = *v;
                       a.finish("angle ANGLE");
                     }});
  }
  // Statements for another type of light say so, rather than "unknown statement".
  const std::string_view typeName = table::lightTypeName(obj.lightType);
  auto otherType = [&](const char* word, const char* which) {
    forms.push_back({word, 0, [&obj, word, which, typeName](const ast::Stmt& st, Args& a) {
                       a.fail(st.headRange,
                              fmt::format("'{}' is for {}; '{}' is a {} light", word, which,
                                          obj.name, typeName),
                              DiagCode::WrongKind);
                     }});
  };
  if (!directional) otherType("direction", "infinite and spot lights");
  if (obj.lightType != LightType::Spot)
    for (const char* w : {"heading", "tilt", "angle"}) otherType(w, "spot lights");
  dispatch(s.block.get(), fmt::format("light '{}'", obj.name), forms, ctx);
  for (auto& k : obj.keys)
    if (k.param == Param::Intensity && k.to < 0) k.to = obj.intensity;
  return obj;
}

}  // namespace ctl::forms
