// The world the cast plays in and how it is filmed: sets (with their lights),
// wind, gravity, the shot list, the render settings and collision warnings.
#include <fmt/format.h>

#include "compiler/sema/forms/form.h"
#include "compiler/sema/model_import.h"
#include "table/limits.h"

namespace ctl::forms {
using namespace decl;

void setForm(const ast::Stmt& s, Args& a, FormContext& ctx) {
  SetDef set;
  set.range = a.here();
  auto name = a.word("a set name");
  a.finish();
  if (!name) return;
  set.name = *name;
  if (!s.block) {
    ctx.diags.error(
        s.headRange,
        "a set is defined with a block ('set NAME { model …; ground 0 }'); to use one, write "
        "'set NAME' inside the scene block",
        DiagCode::MissingBlock);
    return;
  }
  bool ownBackground = false, ownFog = false;
  ModelFileUse* lightsFile = nullptr;  // `lights from "file"`
  SourceRange lightsAt;
  dispatch(s.block.get(), fmt::format("set '{}'", set.name),
           {
               {"model", 0, "model NAME [at (x, y, z)]", "places a model in the set",
                [&](const ast::Stmt&, Args& a) {
                  SetDef::Placed pl;
                  pl.range = a.here();
                  auto m = a.word("a model name");
                  if (!m) return;
                  pl.model = *m;
                  if (a.acceptWord("at"))
                    if (auto v = a.vec3("a position")) pl.at = *v;
                  a.finish();
                  if (a.ok()) set.models.push_back(pl);
                }},
               {"ground", kOnce, "ground HEIGHT", "the height of the ground plane",
                [&](auto&, Args& a) {
                  if (auto v = a.numberIn("the ground level", -1e6, 1e6)) set.ground = *v;
                  a.finish();
                }},
               {"plan", kOnce, "plan perspective|parallel [height H]",
                "how `ctl plan` draws the set: perspective or parallel, from what height",
                [&](auto&, Args& a) {
                  auto p = a.oneOf({"perspective", "parallel"}, "a plan projection");
                  if (p) set.parallelPlan = *p == "parallel";
                  if (a.acceptWord("height"))
                    if (auto h = a.numberIn("the viewer height", 0.001, 1e6)) set.viewerHeight = *h;
                  a.finish();
                }},
               {"light", kBinding | kBlock, "light NAME = point|infinite|spot { … }",
                "one of the set's own lights (§4.5)",
                [&](const ast::Stmt& st, Args& a) {
                  if (auto l = lightForm(st, a, ctx)) {
                    for (const auto& other : set.lights)
                      if (other.name == l->name) {
                        ctx.diags.error(
                            l->range,
                            fmt::format("set '{}' already has a light '{}'", set.name, l->name),
                            DiagCode::DuplicateName);
                        ctx.diags.note(other.range, "first defined here");
                        return;
                      }
                    set.lights.push_back(std::move(*l));
                  }
                }},
               // Appendix A's lighting model: its lights, BCOLOR and FOG (compiler/model_import).
               {"lights", kOnce, "lights from \"file\"",
                "the set's lights, background and fog from an Appendix A file",
                [&](auto&, Args& a) {
                  if (!a.acceptWord("from")) {
                    a.fail(a.here(), "'lights' expects 'from \"file\"', a model description file",
                           DiagCode::MissingValue);
                    return;
                  }
                  lightsAt = a.here();
                  auto f = a.string("a model description file");
                  a.finish();
                  if (f && a.ok() && ctx.openModelFile)
                    lightsFile = ctx.openModelFile(*f, lightsAt);
                }},
               {"background", kOnce, "background (r, g, b)", "the colour behind everything",
                [&](auto&, Args& a) {
                  ownBackground = true;
                  if (auto c = a.rgb("a colour")) set.background = *c;
                  a.finish();
                }},
               {"ambient", kOnce, "ambient LEVEL or ambient (r, g, b)",
                "light everywhere, times a material's colour and surface",
                [&](auto&, Args& a) {
                  if (a.peekNumber()) {
                    if (auto v = a.numberIn("the ambient level", 0, 1))
                      set.ambient = Rgb{*v, *v, *v};
                  } else if (auto c = a.rgb("an ambient colour")) {
                    set.ambient = *c;
                  }
                  a.finish();
                }},
               {"fog", kOnce, "fog DENSITY", "how thickly fog hides distant things",
                [&](auto&, Args& a) {
                  ownFog = true;
                  if (auto v = a.numberIn("fog density", 0, 10)) set.fog = *v;
                  a.finish();
                }},
           },
           ctx);
  if (lightsFile) importLights(set, *lightsFile, lightsAt, ownBackground, ownFog, ctx);
  if (define(ctx, set.name, "set", set.range)) ctx.program.sets[set.name] = std::move(set);
}

void windForm(const ast::Stmt&, Args& a, FormContext& ctx) {
  Wind w;
  w.range = a.stmt().range;
  if (!a.acceptWord("force")) {
    a.fail(a.here(), "'wind' expects 'force B' (Beaufort 0..12)", DiagCode::MissingValue);
    return;
  }
  auto b = a.integer("the Beaufort force", 0, 12);
  if (!b) return;
  w.force = *b;
  if (!a.acceptWord("from")) {
    a.fail(a.here(), "'wind' expects 'from ANGLE', the direction it blows from",
           DiagCode::MissingValue);
    return;
  }
  auto dir = a.angle("the wind direction");
  if (!dir) return;
  w.from = *dir;
  if (a.acceptWord("ramp")) {
    w.ramp = a.duration("the tilt ramp");
    if (!w.ramp) return;
  }
  // SPEC §12: the drift's force scale, with its unit like gravity's; the default is
  // kDefaultWindScale (compiler/motion/wind.h).
  if (a.acceptWord("scale")) {
    const auto* v = a.peek();
    auto k = a.number("the wind scale");
    if (!k) return;
    if (*k < 0 || *k > 1e6) {
      a.fail(v->range, fmt::format("the wind scale must be between 0 and 1000000, not {}", v->text),
             DiagCode::OutOfRange);
      return;
    }
    if (!a.acceptWord("per")) {
      a.fail(a.here(),
             fmt::format("the wind scale needs a unit: write 'scale {} per frame2' or 'per s2'",
                         v->text),
             DiagCode::MissingUnit);
      return;
    }
    auto unit = a.oneOf({"frame2", "s2"}, "a unit");
    if (!unit) return;
    w.scale = *unit == "frame2" ? *k : a.units().perFrame2(*k);
  }
  if (a.acceptWord("frames")) {
    auto f = a.frames();
    if (!f) return;
    w.frames = *f;
  }
  a.finish();
  if (a.ok()) ctx.program.winds.push_back(w);
}

void gravityForm(const ast::Stmt& s, Args& a, FormContext& ctx) {
  const auto* v = a.peek();
  auto g = a.number("the acceleration of gravity");
  if (!g) return;
  if (*g < 0 || *g > 1e6) {
    a.fail(v->range, fmt::format("gravity must be between 0 and 1000000, not {}", v->text),
           DiagCode::OutOfRange);
    return;
  }
  if (!a.acceptWord("per")) {
    a.fail(a.here(),
           fmt::format("gravity needs a unit: write 'gravity {} per frame2' or 'per s2'", v->text),
           DiagCode::MissingUnit);
    return;
  }
  auto unit = a.oneOf({"frame2", "s2"}, "a unit");
  if (!unit) return;
  a.finish();
  if (!a.ok()) return;
  if (ctx.program.gravity) {
    ctx.diags.error(s.headRange, "gravity is given twice", DiagCode::DuplicateProperty);
    return;
  }
  // Units per second² become units per frame² at the scene's frame rate.
  ctx.program.gravity = *unit == "frame2" ? *g : a.units().perFrame2(*g);
}

void shotsForm(const ast::Stmt& s, Args& a, FormContext& ctx) {
  if (!s.block) {
    ctx.diags.error(s.headRange, "'shots' expects a block: shots { main 1..120 }",
                    DiagCode::MissingBlock);
    return;
  }
  a.finish();
  for (const auto& st : s.block->stmts) {
    Args sa(st, ctx.diags, Units{ctx.program.scene.fps});
    sa.setUsage("CAMERA A..B");  // a shot is a camera's name, not a form
    if (!st.binding.empty() || st.block) {
      sa.fail(st.range, "a shot is 'CAMERA A..B'");
      continue;
    }
    Shot shot;
    shot.camera = st.head;
    shot.range = st.headRange;
    auto f = sa.frames();
    sa.finish();
    if (f && sa.ok()) {
      shot.frames = *f;
      ctx.program.shots.push_back(shot);
    }
  }
}

void renderForm(const ast::Stmt& s, Args& a, FormContext& ctx) {
  a.finish();
  RenderSettings& r = ctx.program.render;
  r.range = s.headRange;
  dispatch(
      s.block.get(), "render",
      {
          {"renderer", kOnce, "renderer ray|wire", "ray-traced or wire-frame images",
           [&](auto&, Args& a) {
             if (auto w = a.oneOf({"ray", "wire"}, "a renderer")) r.renderer = *w;
             a.finish();
           }},
          {"samples", kOnce, "samples N", "rays per pixel (antialiasing)",
           [&](auto&, Args& a) {
             if (auto n = a.integer("samples per pixel", 1, table::kMaxSamples)) r.samples = *n;
             a.finish();
           }},
          {"max_depth", kOnce, "max_depth N", "how many reflections and refractions a ray follows",
           [&](auto&, Args& a) {
             if (auto n = a.integer("ray depth", table::kMinDepth, table::kMaxDepth))
               r.maxDepth = *n;
             a.finish();
           }},
          {"output", kOnce, "output \"out/frame.####.png\"",
           "the frames' file names; #### is the frame number",
           [&](auto&, Args& a) {
             if (auto o = a.string("an output file pattern")) r.output = *o;
             a.finish();
           }},
      },
      ctx);
}

void collisionsForm(const ast::Stmt& s, Args& a, FormContext& ctx) {
  if (a.oneOf({"warn"}, "'warn'")) {
    ctx.program.collisionWarnings = true;
    ctx.program.collisionRange = s.range;
  }
  a.finish();
}

}  // namespace ctl::forms
