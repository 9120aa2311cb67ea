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
  a.finish();
  if (!name) return;
  obj.name = *name;
  if (needsForms(s, ctx))
    dispatch(s.block.get(), fmt::format("camera '{}'", obj.name),
             {
                 atForm(obj),
                 heightForm(obj),
                 headingForm(obj),
                 tiltForm(obj),
                 {"lens", kOnce, "lens ANGLE", "the lens (view) angle (§4.2.3)",
                  [&](auto&, Args& a) {
                    if (auto v = angleIn("lens angle", 10, 170)(a)) {
                      obj.lens = *v;
                      obj.declared[Param::Zoom] = a.stmt().range;
                    }
                    a.finish();
                  }},
                 {"zoom", 0, "zoom ANGLE [-> ANGLE] [interpolation] frames A..B",
                  "changes the lens angle over the frames (§4.2.3)",
                  [&](auto&, Args& a) {
                    scalarParam(a, obj, Param::Zoom, angleIn("lens angle", 10, 170), Interp::Faired,
                                &obj.lens);
                  }},
                 {"screen", 0, "screen ANGLE [-> ANGLE] [interpolation] frames A..B",
                  "rotates the image plane (§4.2.4)",
                  [&](auto&, Args& a) {
                    scalarParam(a, obj, Param::Screen, anyAngle("screen rotation"), Interp::Faired,
                                &obj.screen);
                  }},
                 staggerForm(obj, true),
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
  a.finish();
  if (!model) return;
  obj.model = *model;
  if (needsForms(s, ctx))
    dispatch(
        s.block.get(), fmt::format("cast member '{}'", obj.name),
        {
            atForm(obj),
            heightForm(obj),
            headingForm(obj),
            tiltForm(obj),
            {"pivot", kOnce, "pivot (x, y, z)",
             "the centre of rotation, in the model's own units (§2.4.2)",
             [&](auto&, Args& a) {
               if (auto v = a.vec3("a centre of rotation")) obj.pivot = *v;
               a.finish();
             }},
            {"scale", 0, "scale S [-> S] [interpolation] frames A..B",
             "the member's size, uniform (§4.5)",
             [&](auto&, Args& a) {
               scalarParam(a, obj, Param::Scale, numberIn("scale", 1e-6, 1e6), Interp::Linear,
                           &obj.scale);
             }},
            {"squash", 0, "squash FACTOR [-> FACTOR] [interpolation] frames A..B",
             "stretches (FACTOR > 1) or squashes along the motion, keeping the volume (§6.3.1)",
             [&](auto&, Args& a) {
               scalarParam(a, obj, Param::Squash, numberIn("stretch factor", 0.05, 20),
                           Interp::Faired, nullptr);
             }},
            {"mass", kOnce, "mass M", "the member's mass, for the mass facility and gravity (§3.5)",
             [&](auto&, Args& a) {
               const auto* v = a.peek();
               auto m = a.number("a mass");
               if (m && *m <= 0) {
                 a.fail(v->range, fmt::format("mass must be greater than 0, not {}", v->text),
                        DiagCode::OutOfRange);
                 return;
               }
               if (m) obj.mass = *m;
               a.finish();
             }},
            {"air_resistance", kOnce, "air_resistance 0..1",
             "scales gravity's pull by (1 − AR) (§5.3.4)",
             [&](auto&, Args& a) {
               if (auto v = a.numberIn("air resistance", 0, 1)) obj.airResistance = *v;
               a.finish();
             }},
            {"cycle", kBinding, "cycle NAME = MODEL …",
             "a pose cycle: models shown in turn on successive frames (§2.4.2)",
             [&](const ast::Stmt& st, Args& a) {
               std::vector<std::string> poses;
               std::vector<SourceRange> where;
               while (a.ok() && !a.done()) {
                 where.push_back(a.here());
                 if (auto w = a.word("the name of a pose model")) poses.push_back(*w);
               }
               if (poses.empty())
                 a.fail(a.here(), "a pose cycle names one or more models", DiagCode::MissingValue);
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
            {"scheme", kBinding, "scheme MATERIAL = MATERIAL",
             "a colour scheme: the member shows the second material wherever its model has the "
             "first",
             [&](const ast::Stmt& st, Args& a) {
               SourceRange to = a.here();
               auto m = a.word("the material to use instead");
               a.finish();
               if (m) {
                 obj.scheme[st.binding] = *m;
                 obj.schemeRanges[st.binding] = {st.bindingRange, to};
               }
             }},
            {"cue", kOnce, "cue FRAME", "the frame the member enters the scene (§4.5)",
             [&](auto&, Args& a) {
               if (auto f = a.integer("the cue (entry) frame", -10000000, 10000000)) obj.cue = *f;
               a.finish();
             }},
            {"cut", kOnce, "cut FRAME", "the frame the member leaves the scene (§4.5)",
             [&](auto&, Args& a) {
               if (auto f = a.integer("the cut (exit) frame", -10000000, 10000000)) obj.cut = *f;
               a.finish();
             }},
            {"pose", 0, "pose CYCLE frames A..B",
             "switches to a pose cycle for the frames (§2.4.2)",
             [&](auto&, Args& a) {
               Key k;
               k.param = Param::Pose;
               k.range = a.stmt().range;
               k.targetRange = a.here();
               auto c = a.word("the name of a pose cycle");
               if (!c) return;
               k.target = *c;
               if (!keyFrames(a, k)) return;
               a.finish();
               if (a.ok()) obj.keys.push_back(k);
             }},
            {"color", 0, "color MATERIAL (r, g, b) [-> (r, g, b)] [interpolation] frames A..B",
             "changes the colour of one of the model's materials (§5.4.3 i)",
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
                 a.finish();
                 if (a.ok()) {
                   obj.materialColours[k.target] = k.vec;
                   obj.materialColourRanges[k.target] = {k.range, k.targetRange};
                 }
                 return;
               }
               k.interp = interp ? *interp : Interp::Linear;
               if (!keyFrames(a, k)) return;
               a.finish();
               if (a.ok()) obj.keys.push_back(k);
             }},
            staggerForm(obj, false),
            {"anticipate", 0, "anticipate DISTANCE frames A..B",
             "winds up against the coming motion before it starts (§6.3.1)",
             [&](auto&, Args& a) {
               Anticipation an;
               an.range = a.stmt().range;
               auto d = a.numberIn("the wind-up distance", 0, 1e6);
               if (!d) return;
               an.distance = *d;
               Key k;
               if (!keyFrames(a, k)) return;
               an.frames = k.frames;
               a.finish();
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
  a.finish();
  if (!type) return {};
  obj.lightType = *table::lightTypeNamed(*type);
  bool directional = obj.lightType != LightType::Point;
  std::vector<Form> forms = {
      atForm(obj),
      {"color", kOnce, "color (r, g, b)", "the light's colour",
       [&](auto&, Args& a) {
         if (auto c = a.rgb("a colour")) obj.colour = *c;
         a.finish();
       }},
      {"intensity", 0, "intensity I [-> I] [interpolation] frames A..B",
       "the light's brightness, 0..1 (§4.2.5)",
       [&](auto&, Args& a) {
         scalarParam(a, obj, Param::Intensity, numberIn("intensity", 0, 1), Interp::Linear,
                     &obj.intensity);
       }},
      {"fade", 0, "fade in|out [interpolation] frames A..B",
       "raises the intensity from 0, or lowers it to 0, over the frames (§4.2.5)",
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
         a.finish();
         if (a.ok()) obj.keys.push_back(k);
       }},
  };
  if (directional) {
    forms.push_back({"direction", kOnce, "direction (x, y, z)",
                     "the way an infinite or spot light shines", [&](auto&, Args& a) {
                       const auto* v = a.peek();
                       auto d = a.vec3("a direction");
                       if (!d) return;
                       if (std::fabs((*d)[0]) + std::fabs((*d)[1]) + std::fabs((*d)[2]) < 1e-12) {
                         a.fail(v->range, "a direction cannot be (0, 0, 0)");
                         return;
                       }
                       obj.direction = *d;
                       a.finish();
                     }});
  }
  if (obj.lightType == LightType::Spot) {
    forms.push_back(headingForm(obj));
    forms.push_back(tiltForm(obj));
    forms.push_back(
        {"angle", kOnce, "angle ANGLE", "a spot light's cone angle", [&](auto&, Args& a) {
           if (auto v = angleIn("spot angle", 1, 179)(a)) obj.spotAngle = *v;
           a.finish();
         }});
  }
  // Statements for another type of light say so, rather than "unknown statement".
  const std::string_view typeName = table::lightTypeName(obj.lightType);
  auto otherType = [&](const char* word, const char* which) {
    // No usage: the form is documented where it belongs (formDocs keeps that one).
    forms.push_back({word, 0, "", "", [&obj, word, which, typeName](const ast::Stmt& st, Args& a) {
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
