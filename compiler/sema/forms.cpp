#include "compiler/sema/forms.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <set>

#include "compiler/sema/args.h"
#include "compiler/sema/model_import.h"
#include "compiler/syntax/spelling.h"
#include "compiler/motion/verifier.h"

namespace ctl {
using namespace decl;
namespace {

using K = ast::Value::Kind;

enum Shape : unsigned { kPlain = 0, kBinding = 1, kBlock = 2, kOnce = 4 };

struct Form {
  std::string word;
  unsigned shape;
  std::function<void(const ast::Stmt&, Args&)> handle;
};

// One block's statements, each to its form; unknown words and misplaced
// bindings or blocks are reported here, once for every context.
void dispatch(const ast::Block* block, const std::string& where, const std::vector<Form>& forms,
              FormContext& ctx) {
  if (!block) return;
  std::map<std::string, SourceRange> seen;
  std::vector<std::string> words;
  for (const auto& f : forms) words.push_back(f.word);
  for (const auto& s : block->stmts) {
    const Form* form = nullptr;
    for (const auto& f : forms)
      if (f.word == s.head) form = &f;
    if (!form) {
      std::string hint = closestMatch(s.head, words);
      ctx.diags.error(s.headRange,
                      hint.empty() ? fmt::format("unknown statement '{}' in {}", s.head, where)
                                   : fmt::format("unknown statement '{}' in {}; did you mean '{}'?",
                                                 s.head, where, hint),
                      "unknown-statement");
      continue;
    }
    if (!s.binding.empty() && !(form->shape & kBinding)) {
      ctx.diags.error(s.bindingRange, fmt::format("'{}' does not take a 'name =' binding", s.head),
                      "unexpected-binding");
      continue;
    }
    if ((form->shape & kBinding) && s.binding.empty()) {
      ctx.diags.error(s.headRange,
                      fmt::format("'{}' needs a name: write '{} NAME = …'", s.head, s.head),
                      "missing-name");
      continue;
    }
    if (s.block && !(form->shape & kBlock)) {
      ctx.diags.error(s.block->open, fmt::format("'{}' does not take a block", s.head),
                      "unexpected-block");
      continue;
    }
    if (form->shape & kOnce) {
      auto [it, fresh] = seen.emplace(s.head, s.headRange);
      if (!fresh) {
        ctx.diags.error(s.headRange, fmt::format("'{}' is given twice in {}", s.head, where),
                        "duplicate-property");
        ctx.diags.note(it->second, "first given here");
        continue;
      }
    }
    Args args(s, ctx.diags, Units{ctx.program.scene.fps});
    args.setStatementWords(&words);
    form->handle(s, args);
  }
}

bool define(FormContext& ctx, const std::string& name, const std::string& kind,
            const SourceRange& at) {
  auto [it, fresh] = ctx.names.emplace(name, Declaration{kind, at});
  if (!fresh) {
    ctx.diags.error(at, fmt::format("'{}' is already defined (as a {})", name, it->second.kind),
                    "duplicate-name");
    ctx.diags.note(it->second.range, "first defined here");
    return false;
  }
  return true;
}

std::string resolvePath(const FormContext& ctx, const std::string& p) {
  std::filesystem::path path(p);
  if (path.is_absolute()) return p;
  return (std::filesystem::path(ctx.directory) / path).lexically_normal().string();
}

// ------------------------------------------------------------ scene
void sceneForm(const ast::Stmt& s, Args& a, FormContext& ctx) {
  Scene& sc = ctx.program.scene;
  if (ctx.sceneSeen) {
    ctx.diags.error(s.headRange, "a script has one 'scene' statement", "duplicate-scene");
    ctx.diags.note(sc.range, "the scene is first given here");
    return;
  }
  ctx.sceneSeen = true;
  sc.range = s.headRange;
  if (a.peek() && a.peek()->kind == K::String) sc.title = *a.string("a title");
  a.finish("scene \"title\" { … }");
  // fps first: other statements convert seconds with it.
  if (s.block)
    for (const auto& st : s.block->stmts)
      if (st.head == "fps" && st.values.size() == 1 && st.values[0].kind == K::Number &&
          st.values[0].number > 0 && st.values[0].number <= 1000)
        sc.fps = st.values[0].number;
  dispatch(s.block.get(), "scene",
           {
               {"number", kOnce,
                [&](auto&, Args& a) {
                  if (auto n = a.integer("the scene number", 0, 1000000)) sc.number = *n;
                  a.finish("number N");
                }},
               {"start", kOnce,
                [&](auto&, Args& a) {
                  if (auto n = a.integer("the initial frame", 0, 10000000)) sc.start = *n;
                  a.finish("start FRAME");
                }},
               {"end", kOnce,
                [&](auto&, Args& a) {
                  if (auto n = a.integer("the last frame", 0, 10000000)) sc.end = *n;
                  a.finish("end FRAME");
                }},
               {"fps", kOnce,
                [&](auto&, Args& a) {
                  if (auto n = a.numberIn("the frame rate", 1, 1000)) sc.fps = *n;
                  a.finish("fps N");
                }},
               {"field", kOnce,
                [&](const ast::Stmt& st, Args& a) {
                  const auto* v = a.peek();
                  if (!v || v->kind != K::Ratio) {
                    a.fail(v ? v->range : st.headRange, "'field' expects a ratio such as 36:50");
                    return;
                  }
                  if (v->number < 1 || v->second < 1 || v->number != std::floor(v->number) ||
                      v->second != std::floor(v->second) || v->number > 1000 || v->second > 1000) {
                    a.fail(v->range, "a field ratio is two whole numbers from 1 to 1000");
                    return;
                  }
                  // §4.5: "a height to width ratio of 36:50".
                  sc.fieldH = int(v->number);
                  sc.fieldW = int(v->second);
                  Args rest = a;
                  (void)rest;
                  if (st.values.size() > 1)
                    a.fail(st.values[1].range, "unexpected value after the field ratio",
                           "extra-value");
                }},
               {"width", kOnce,
                [&](auto&, Args& a) {
                  if (auto n = a.integer("the image width", 8, 16384)) sc.width = *n;
                  a.finish("width PIXELS");
                }},
               {"set", kOnce,
                [&](const ast::Stmt&, Args& a) {
                  sc.setRange = a.here();
                  if (auto w = a.word("the name of a set")) sc.set = *w;
                  a.finish("set NAME");
                }},
               {"double_framing", kOnce,
                [&](auto&, Args& a) {
                  sc.doubleFraming = true;
                  a.finish("double_framing");
                }},
           },
           ctx);
}

// ------------------------------------------------------------ materials
void materialForm(const ast::Stmt& s, Args& a, FormContext& ctx) {
  Material m;
  m.range = a.here();
  auto name = a.word("a material name");
  a.finish("material NAME { … }");
  if (!name) return;
  m.name = *name;
  auto unit = [&](const char* word, double& field) {
    return Form{word, kOnce, [&field, word](auto&, Args& a) {
                  if (auto v = a.numberIn(word, 0, 1)) field = *v;
                  a.finish(fmt::format("{} 0..1", word).c_str());
                }};
  };
  dispatch(s.block.get(), fmt::format("material '{}'", m.name),
           {
               {"color", kOnce,
                [&](auto&, Args& a) {
                  if (auto c = a.rgb("a colour")) m.colour = *c;
                  a.finish("color (r, g, b)");
                }},
               unit("surface", m.surface),
               unit("reflection", m.reflection),
               unit("mirror", m.mirror),
               unit("translucency", m.translucency),
               {"atten_rate", kOnce,
                [&](auto&, Args& a) {
                  if (auto v = a.numberIn("attenuation rate", 0, 1000)) m.attenRate = *v;
                  a.finish("atten_rate RATE");
                }},
               {"refraction", kOnce,
                [&](auto&, Args& a) {
                  if (auto v = a.numberIn("refraction index", 1, 5)) m.refraction = *v;
                  a.finish("refraction INDEX");
                }},
               {"texture", kOnce,
                [&](auto&, Args& a) {
                  if (auto f = a.string("an image file name")) m.texture = resolvePath(ctx, *f);
                  a.finish("texture \"file.png\"");
                }},
           },
           ctx);
  if (meetsImportedMaterial(m, ctx)) return;  // a model file gave it first
  if (define(ctx, m.name, "material", m.range)) ctx.program.materials[m.name] = std::move(m);
}

// ------------------------------------------------------------ models

void primitiveForm(const ast::Stmt& s, Args& a, FormContext& ctx, Model& model,
                   std::map<std::string, SourceRange>& local) {
  Primitive p;
  p.name = s.binding;
  p.range = s.bindingRange;
  auto kind = a.oneOf(table::shapeWords(), "a primitive");
  a.finish("primitive NAME = sphere|cube|… { center …; rotation …; scale … }");
  if (!kind) return;
  p.shape = *table::shapeNamed(*kind);
  dispatch(s.block.get(), fmt::format("primitive '{}'", p.name),
           {
               {"center", kOnce,
                [&](auto&, Args& a) {
                  if (auto v = a.vec3("a centre")) p.centre = *v;
                  a.finish("center (x, y, z)");
                }},
               {"rotation", kOnce,
                [&](auto&, Args& a) {
                  const auto* at = a.peek();
                  auto v = a.vec3("rotation angles");
                  if (!v) return;
                  if (!a.acceptWord("deg")) {
                    a.fail(at->range, "rotation angles need a unit: write (x, y, z) deg",
                           "missing-unit");
                    return;
                  }
                  p.rotation = *v;
                  a.finish("rotation (x, y, z) deg");
                }},
               {"scale", kOnce,
                [&](auto&, Args& a) {
                  if (auto v = a.scaleValue("scale")) p.scale = *v;
                  a.finish("scale S  or  scale (sx, sy, sz)");
                }},
               {"tube", kOnce,
                [&](auto&, Args& a) {
                  if (p.shape != table::Shape::Torus) {
                    a.fail(a.stmt().headRange,
                           "'tube' is the radius of a torus' tube; this is not a torus");
                    return;
                  }
                  if (auto v = a.numberIn("tube radius", 0.001, 0.999)) p.tube = *v;
                  a.finish("tube RADIUS");
                }},
           },
           ctx);
  auto [it, fresh] = local.emplace(p.name, p.range);
  if (!fresh) {
    ctx.diags.error(
        p.range, fmt::format("primitive '{}' is already defined in model '{}'", p.name, model.name),
        "duplicate-name");
    ctx.diags.note(it->second, "first defined here");
    return;
  }
  model.primitives.push_back(std::move(p));
}

// `quiet`: the model's primitives had errors, so a name not found is most likely
// one of those and is not reported again.
int csgFrom(const ast::Csg& c, const Model& m, CsgTree& tree, FormContext& ctx, bool& ok,
            bool quiet) {
  if (c.op == ast::Csg::Op::Leaf) {
    int primitive = -1;
    for (size_t i = 0; i < m.primitives.size(); ++i)
      if (m.primitives[i].name == c.name) primitive = int(i);
    if (primitive < 0 && quiet) {
      ok = false;
    } else if (primitive < 0) {
      std::vector<std::string> names;
      for (const auto& p : m.primitives) names.push_back(p.name);
      std::string hint = closestMatch(c.name, names);
      ctx.diags.error(c.range,
                      fmt::format("no primitive '{}' in model '{}'{}", c.name, m.name,
                                  hint.empty() ? "" : fmt::format("; did you mean '{}'?", hint)),
                      "unknown-name");
      ok = false;
    }
    return csgLeaf(tree, primitive);
  }
  if (!c.left || !c.right) {
    ok = false;
    return -1;
  }
  const int left = csgFrom(*c.left, m, tree, ctx, ok, quiet);
  const int right = csgFrom(*c.right, m, tree, ctx, ok, quiet);
  return csgCombine(tree, csgOpOf(c.op), left, right);
}

void modelForm(const ast::Stmt& s, Args& a, FormContext& ctx) {
  Model m;
  m.range = a.here();
  auto name = a.word("a model name");
  if (!name) return;
  m.name = *name;
  if (a.acceptWord("from")) {
    // An Appendix A model description file (compiler/model_import).
    SourceRange fileAt = a.here();
    auto f = a.string("a model description file");
    if (f) m.sourceFile = resolvePath(ctx, *f);
    a.finish("model NAME from \"file\"");
    if (s.block) {
      ctx.diags.error(s.block->open, "a model read from a file has no block", "unexpected-block");
      return;
    }
    if (!f || !a.ok() || !define(ctx, m.name, "model", m.range)) return;
    if (ModelFileUse* use = ctx.openModelFile ? ctx.openModelFile(*f, fileAt) : nullptr)
      importModel(m, *use, fileAt, ctx);
    ctx.program.models[m.name] = std::move(m);
    return;
  }
  a.finish("model NAME { primitive …; display … made_of … }");
  if (!s.block) {
    ctx.diags.error(s.headRange,
                    fmt::format("model '{}' needs a block of primitives and displays", m.name),
                    "missing-block");
    return;
  }
  std::map<std::string, SourceRange> local;
  std::vector<const ast::Stmt*> displays;
  size_t errorsBefore = ctx.diags.errorCount();
  dispatch(s.block.get(), fmt::format("model '{}'", m.name),
           {
               {"primitive", kBinding | kBlock,
                [&](const ast::Stmt& st, Args& a) { primitiveForm(st, a, ctx, m, local); }},
               {"display", kPlain, [&](const ast::Stmt& st, Args&) { displays.push_back(&st); }},
           },
           ctx);
  bool primitiveErrors = ctx.diags.errorCount() > errorsBefore;
  // Displays after all primitives, so a display may name one defined below it.
  for (const ast::Stmt* st : displays) {
    Args a(*st, ctx.diags, Units{ctx.program.scene.fps});
    if (!a.acceptWord("made_of")) {
      // `display a - made_of red` reads 'made_of' as the operand of '-'.
      const ast::Csg* last = st->csg.get();
      while (last && last->right) last = last->right.get();
      if (last && last->op == ast::Csg::Op::Leaf && last->name == "made_of")
        a.fail(last->range,
               last == st->csg.get()
                   ? "'display' needs a shape before 'made_of'"
                   : "the shape ends with an operator: a primitive is missing before 'made_of'",
               "missing-value");
      else
        a.fail(a.here(), "'display' expects 'made_of MATERIAL' after the shape", "missing-value");
      continue;
    }
    ModelPart part;
    part.range = st->range;
    part.materialRange = a.here();
    auto mat = a.word("a material name");
    a.finish("display SHAPE made_of MATERIAL");
    if (!mat || !st->csg) continue;
    part.material = *mat;
    bool ok = true;
    csgFrom(*st->csg, m, part.shape, ctx, ok, primitiveErrors);
    if (ok) m.parts.push_back(std::move(part));
  }
  if (m.parts.empty() && !displays.size())
    ctx.diags.error(
        m.range,
        fmt::format("model '{}' displays nothing: add 'display SHAPE made_of MATERIAL'", m.name),
        "empty-model");
  if (define(ctx, m.name, "model", m.range)) ctx.program.models[m.name] = std::move(m);
}

// ------------------------------------------------------------ keyed parameters
std::optional<Interp> interpWord(Args& a) {
  static const std::vector<std::pair<const char*, Interp>> words = {
      {"linear", Interp::Linear},         {"faired", Interp::Faired},
      {"gravity", Interp::Gravity},       {"constant", Interp::Constant},
      {"accelerate", Interp::Accelerate}, {"decelerate", Interp::Decelerate}};
  for (auto [w, i] : words)
    if (a.acceptWord(w)) return i;
  return {};
}

// `frames A..B` or `frame N` — required on every keyed statement.
bool keyFrames(Args& a, Key& k) {
  if (a.acceptWord("frames") || a.acceptWord("frame")) {
    if (auto f = a.frames()) {
      k.frames = *f;
      return true;
    }
    return false;
  }
  a.fail(a.here(),
         fmt::format("'{}' needs the frames it applies to: add 'frames A..B' or 'frame N'",
                     a.stmt().head),
         "missing-frames");
  return false;
}

using ReadFn = std::function<std::optional<double>(Args&)>;

ReadFn angleIn(const char* what, double lo, double hi) {
  return [what, lo, hi](Args& a) -> std::optional<double> {
    const auto* v = a.peek();
    auto x = a.angle(what);
    if (x && (*x < lo || *x > hi)) {
      const ast::Value& unit = v[1];  // angle() took the number and its unit
      a.fail(v->range,
             fmt::format("{} must be between {}deg and {}deg, not {}{}", what, lo, hi, v->text,
                         unit.text),
             "out-of-range");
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

// PARAM V [-> V] [interpolation] frames A..B | frame N   (keyed), or PARAM V (initial value).
void scalarParam(Args& a, Object& obj, Param p, const ReadFn& read, Interp defaultInterp,
                 double* initial, const char* usage) {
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
    a.finish(usage);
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
  a.finish(usage);
  if (a.ok()) obj.keys.push_back(k);
}

void headingParam(Args& a, Object& obj) {
  const char* usage =
      "heading ANGLE | heading fixed|pan ANGLE | point (x, z) | track CAST | revolve ANGLE "
      "clockwise|anticlockwise "
      "| tangent [offset ANGLE] … frames A..B";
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
  a.finish(usage);
  if (a.ok()) obj.keys.push_back(k);
}

void staggerForm(Args& a, Object& obj, bool camera) {
  const char* usage =
      "stagger [view] N swings ANGLE [about x|y|z|(x, y, z)] [decay linear|exponential] frames "
      "A..B";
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
    a.fail(a.here(), "'stagger' expects 'swings' after the number of swings", "missing-value");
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
  a.finish(usage);
  if (a.ok()) obj.staggers.push_back(st);
}

Form atForm(Object& obj) {
  return {"at", kOnce, [&obj](auto&, Args& a) {
            if (auto v = a.vec3("a position")) {
              obj.position = *v;
              obj.declared[Param::Position] = obj.declared[Param::Height] = a.stmt().range;
            }
            a.finish("at (x, y, z)");
          }};
}

Form heightForm(Object& obj) {
  return {"height", 0, [&obj](auto&, Args& a) {
            scalarParam(a, obj, Param::Height, numberIn("height", -1e6, 1e6), Interp::Linear,
                        &obj.position[1],
                        "height H [-> H] [linear|faired|gravity|constant|…] frames A..B");
          }};
}

Form tiltForm(Object& obj) {
  return {"tilt", 0, [&obj](auto&, Args& a) {
            scalarParam(a, obj, Param::Tilt, angleIn("tilt", -90, 90), Interp::Linear, &obj.tilt,
                        "tilt ANGLE [-> ANGLE] [interpolation] frames A..B");
          }};
}

Form headingForm(Object& obj) {
  return {"heading", 0, [&obj](auto&, Args& a) { headingParam(a, obj); }};
}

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
           "missing-name");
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
                           "out-of-range");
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
                    a.fail(a.here(), "a pose cycle names one or more models", "missing-value");
                  if (!a.ok()) return;
                  if (obj.cycles.count(st.binding)) {
                    a.fail(st.bindingRange,
                           fmt::format("pose cycle '{}' is already defined", st.binding),
                           "duplicate-name");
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
           "missing-name");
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
                              "wrong-kind");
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

// ------------------------------------------------------------ tracks and paths
void trackForm(const ast::Stmt& s, Args& a, FormContext& ctx) {
  TrackDef t;
  t.name = s.binding;
  t.range = s.bindingRange;
  if (t.name.empty()) {
    a.fail(
        s.headRange,
        "'track' needs a name and a kind: write 'track NAME = polyline|bspline|circle|freehand …'",
        "missing-name");
    return;
  }
  auto kind = a.oneOf({"polyline", "bspline", "circle", "freehand"}, "a track kind");
  if (!kind) return;
  if (*kind == "circle") {
    t.kind = TrackForm::Circle;
    t.resolution = 36;
    const char* usage =
        "track NAME = circle center (x, z) radius R [start ANGLE] [clockwise|anticlockwise]";
    if (!a.acceptWord("center")) {
      a.fail(a.here(), "a circle track expects 'center (x, z)'", "missing-value");
      return;
    }
    auto c = a.vec2("the centre");
    if (!c) return;
    t.centre = *c;
    if (!a.acceptWord("radius")) {
      a.fail(a.here(), "a circle track expects 'radius R' after its centre", "missing-value");
      return;
    }
    const auto* rv = a.peek();
    auto r = a.number("a radius");
    if (!r) return;
    if (*r <= 0) {
      a.fail(rv->range, "a circle's radius must be greater than 0", "out-of-range");
      return;
    }
    t.radius = *r;
    if (a.acceptWord("start")) {
      auto st = a.angle("the start angle");
      if (!st) return;
      t.startAngle = *st;
    }
    if (a.acceptWord("anticlockwise"))
      t.clockwise = false;
    else
      a.acceptWord("clockwise");
    a.finish(usage);
  } else {
    t.kind = *kind == "polyline"  ? TrackForm::Polyline
             : *kind == "bspline" ? TrackForm::BSpline
                                  : TrackForm::Freehand;
    while (a.ok() && a.peek() && a.peek()->kind == K::Vector)
      if (auto p = a.vec2("a track point")) t.points.push_back(*p);
    if (a.acceptWord("closed")) {
      if (t.kind != TrackForm::BSpline && t.kind != TrackForm::Polyline) {
        a.fail(a.stmt().values.back().range, "only bspline and polyline tracks can be closed");
        return;
      }
      t.closed = true;
    }
    a.finish("track NAME = polyline|bspline|freehand (x, z) (x, z) … [closed]");
    if (!a.ok()) return;
    size_t need = t.kind == TrackForm::BSpline ? (t.closed ? 3 : 2) : 2;
    if (t.points.size() < need) {
      a.fail(
          s.values.empty() ? s.headRange : s.values[0].range,
          fmt::format("a {} track needs at least {} points, not {}", *kind, need, t.points.size()),
          "too-few-points");
      return;
    }
  }
  if (!a.ok()) return;
  dispatch(s.block.get(), fmt::format("track '{}'", t.name),
           {
               {"resolution", kOnce,
                [&](auto&, Args& a) {
                  if (auto n = a.integer("points per segment", 1, 10000)) t.resolution = *n;
                  a.finish("resolution N");
                }},
               {"cv", 0,
                [&](const ast::Stmt& st, Args& a) {
                  if (t.kind != TrackForm::BSpline) {
                    a.fail(st.headRange,
                           "'cv' moves a B-spline control vertex; this track is not a bspline");
                    return;
                  }
                  const auto* iv = a.peek();
                  auto i = a.integer("a control vertex number", 0, 1000000);
                  if (!i) return;
                  int count = int(t.points.size()) + (t.closed ? 0 : 2);
                  if (*i >= count) {
                    a.fail(iv->range,
                           fmt::format("track '{}' has control vertices 0..{}", t.name, count - 1),
                           "out-of-range");
                    return;
                  }
                  auto p = a.vec2("the control vertex's new place");
                  a.finish("cv I (x, z)");
                  if (p) t.overrides[*i] = *p;
                }},
           },
           ctx);
  if (define(ctx, t.name, "track", t.range)) ctx.program.tracks[t.name] = std::move(t);
}

void segmentEnd(Args& a, Segment& seg) {
  if (a.acceptWord("for")) {
    const auto* v = a.peek();
    if (v && v->kind == K::Percent) {
      auto p = a.percent("a percentage of the track");
      if (p && (*p <= 0 || *p > 100)) {
        a.fail(v->range, "a percentage of the track is more than 0% and at most 100%",
               "out-of-range");
        return;
      }
      if (p) seg.end = {SegmentEnd::Kind::Fraction, *p / 100.0, {}};
      return;
    }
    auto d = a.number("a distance along the track, or a percentage of it");
    if (d && *d <= 0) {
      a.fail(v->range, "a segment's length must be greater than 0", "out-of-range");
      return;
    }
    if (d) seg.end = {SegmentEnd::Kind::Length, *d, {}};
  } else if (a.acceptWord("to")) {
    if (a.acceptWord("end")) {
      seg.end.kind = SegmentEnd::Kind::End;
    } else if (a.peek() && a.peek()->kind == K::Vector) {
      if (auto p = a.vec2("a point near the track")) seg.end = {SegmentEnd::Kind::Point, 0, *p};
    } else {
      const auto* v = a.peek();
      auto d = a.number("a distance along the track, 'end' or a point (x, z)");
      if (d && *d < 0) {
        a.fail(v->range, "a distance along the track cannot be negative", "out-of-range");
        return;
      }
      if (d) seg.end = {SegmentEnd::Kind::To, *d, {}};
    }
  }
}

// The verifier's warnings (§3.6.1), silenceable per segment with `nowarn CODE`.
const std::vector<std::string>& verifierWarnings() {
  static const std::vector<std::string> codes = [] {
    std::vector<std::string> out;
    for (int f = 0; f <= int(Finding::InvalidSegment); ++f)
      if (!isError(Finding(f))) out.emplace_back(findingCode(Finding(f)));
    return out;
  }();
  return codes;
}

void segmentForm(const ast::Stmt& s, Args& a, Path& path, SegmentStyle style) {
  Segment seg;
  seg.style = style;
  seg.range = s.range;
  if (a.peekNumber()) {
    auto d = a.duration("the segment's duration");
    if (!d) return;
    if (*d < 1) {
      a.fail(s.values[0].range, "a segment lasts at least 1 frame", "out-of-range");
      return;
    }
    seg.frames = *d;
  }
  segmentEnd(a, seg);
  if (style == SegmentStyle::Fair) {
    if (!a.acceptWord("in")) {
      a.fail(a.here(), "'fair' expects 'in N frames' (the in-fairing)", "missing-value");
      return;
    }
    auto n = a.duration("the in-fairing");
    if (!n) return;
    seg.fairIn = *n;
    if (a.acceptWord("out")) {
      auto m = a.duration("the out-fairing");
      if (!m) return;
      seg.fairOut = *m;
    }
    seg.method = SegmentMethod::Fairing;
  }
  if (style == SegmentStyle::Fair && a.peekWord("method")) {
    a.fail(a.peek()->range, "'fair' is sinusoidal fairing (§3.4.2); it takes no other method");
    return;
  }
  if (a.acceptWord("method")) {
    auto m = a.oneOf({"law", "trig", "arithmetic", "fairing"}, "a method");
    if (!m) return;
    seg.method = *m == "law"          ? SegmentMethod::Law
                 : *m == "trig"       ? SegmentMethod::Trig
                 : *m == "arithmetic" ? SegmentMethod::Arithmetic
                                      : SegmentMethod::Fairing;
  }
  if (a.acceptWord("nowarn")) {
    // A word cannot hold '-', so scripts spell the codes with '_': nowarn sudden_halt.
    auto spelt = [](std::string code) {
      std::replace(code.begin(), code.end(), '-', '_');
      return code;
    };
    std::vector<std::string> words;
    for (const auto& code : verifierWarnings()) words.push_back(spelt(code));
    while (a.ok() && !a.done()) {
      const auto* v = a.peek();
      auto w = a.word("a verifier warning to silence");
      if (!w) return;
      auto it = std::find(words.begin(), words.end(), *w);
      if (it == words.end()) {
        std::string hint = closestMatch(*w, words);
        a.fail(v->range,
               fmt::format("no verifier warning '{}'{}", *w,
                           hint.empty() ? "" : fmt::format("; did you mean '{}'?", hint)),
               "unknown-warning");
        return;
      }
      seg.nowarn.push_back(verifierWarnings()[it - words.begin()]);
    }
  }
  a.finish(
      "STYLE [N frames] [for D | for P% | to D | to end | to (x, z)] [method M] [nowarn WARNING…]");
  if (!a.ok()) return;
  // What each style needs (§3.3.1).
  auto need = [&](bool ok, const char* what) {
    if (!ok) a.fail(s.headRange, fmt::format("'{}' needs {}", s.head, what), "missing-value");
    return ok;
  };
  bool hasEnd = seg.end.kind != SegmentEnd::Kind::None;
  switch (style) {
    case SegmentStyle::Hold:
      if (!need(seg.frames.has_value(), "a duration: 'hold N frames'")) return;
      if (hasEnd) {
        a.fail(s.headRange, "'hold' stays where it is: it takes a duration, not a distance");
        return;
      }
      break;
    case SegmentStyle::Constant:
      if (!need(seg.frames || hasEnd, "a duration or a distance")) return;
      break;
    default:
      if (!path.mass &&
          !need(seg.frames && hasEnd, "a duration and a distance, e.g. '12 frames for 4'"))
        return;
      if (path.mass && !need(seg.frames.has_value(), "a duration (the mass decides the distance)"))
        return;
  }
  if (style == SegmentStyle::Fair && seg.frames && seg.fairIn + seg.fairOut > *seg.frames) {
    a.fail(s.headRange, "the in- and out-fairing are longer than the segment", "out-of-range");
    return;
  }
  path.segments.push_back(std::move(seg));
}

void pathForm(const ast::Stmt& s, Args& a, FormContext& ctx) {
  Path p;
  p.range = s.range;
  p.objectRange = a.here();
  auto obj = a.word("the object that moves");
  if (!obj) return;
  p.object = *obj;
  if (a.acceptWord("follows")) {
    auto lead = a.word("the object whose path it shares");
    if (!lead) return;
    p.follows = *lead;
    p.trackRange = s.values[2].range;
    if (a.acceptWord("lag")) {
      auto lag = a.duration("the lag");
      if (!lag) return;
      p.lag = *lag;
    }
    a.finish("path OBJECT follows OBJECT [lag N frames]");
    if (s.block) {
      ctx.diags.error(s.block->open, "a shared path takes its motion from the leader: no block",
                      "unexpected-block");
      return;
    }
  } else {
    if (!a.acceptWord("on")) {
      a.fail(a.here(), "'path' expects 'on TRACK' or 'follows OBJECT'", "missing-value");
      return;
    }
    p.trackRange = a.here();
    auto t = a.word("a track name");
    if (!t) return;
    p.track = *t;
    if (a.acceptWord("from")) {
      if (!a.acceptWord("frame")) {
        a.fail(a.here(), "'from' expects 'frame N'", "missing-value");
        return;
      }
      p.startRange = a.here();
      auto f = a.integer("the first frame", -10000000, 10000000);
      if (!f) return;
      p.start = *f;
    }
    a.finish("path OBJECT on TRACK [from frame N] { segments }");
    if (!a.ok()) return;
    // The mass facility changes what segments need, so read it first.
    if (s.block)
      for (const auto& st : s.block->stmts)
        if (st.head == "mass" && !p.mass) {
          p.mass = true;
          p.massRange = st.headRange;
        }
    auto seg = [&](const char* w, SegmentStyle style) {
      return Form{w, 0,
                  [&p, style](const ast::Stmt& st, Args& a) { segmentForm(st, a, p, style); }};
    };
    dispatch(s.block.get(), fmt::format("path of '{}'", p.object),
             {
                 seg("accelerate", SegmentStyle::Accelerate),
                 seg("decelerate", SegmentStyle::Decelerate),
                 seg("constant", SegmentStyle::Constant),
                 seg("hold", SegmentStyle::Hold),
                 seg("ease", SegmentStyle::Ease),
                 seg("fair", SegmentStyle::Fair),
                 {"mass", kOnce,
                  [&](auto&, Args& a) {
                    if (a.acceptWord("method")) {
                      auto m = a.oneOf({"a", "b"}, "a mass method");
                      if (!m) return;
                      p.massMethod = *m == "a" ? Path::MassMethod::A : Path::MassMethod::B;
                    }
                    if (a.acceptWord("distance")) {
                      const auto* v = a.peek();
                      auto d = a.number("the distance a unit mass covers");
                      if (!d) return;
                      if (*d <= 0) {
                        a.fail(v->range, "the distance must be greater than 0", "out-of-range");
                        return;
                      }
                      p.massDistance = *d;
                      if (!a.acceptWord("in")) {
                        a.fail(a.here(), "'mass distance D' expects 'in N frames'",
                               "missing-value");
                        return;
                      }
                      const auto* tv = a.peek();
                      auto n = a.duration("the time it takes");
                      if (!n) return;
                      if (*n < 1) {
                        a.fail(tv->range, "the time must be at least 1 frame", "out-of-range");
                        return;
                      }
                      p.massFrames = *n;
                    }
                    a.finish("mass [method a|b] [distance D in N frames]");
                  }},
                 {"double_framing", kOnce,
                  [&](auto&, Args& a) {
                    p.doubleFraming = true;
                    a.finish("double_framing");
                  }},
             },
             ctx);
    static const std::set<std::string> segmentWords = {"accelerate", "decelerate", "constant",
                                                       "hold",       "ease",       "fair"};
    bool anySegment = false;
    if (s.block)
      for (const auto& st : s.block->stmts) anySegment |= segmentWords.count(st.head) > 0;
    if (!anySegment)
      ctx.diags.error(s.headRange, fmt::format("the path of '{}' has no motion segments", p.object),
                      "empty-path");
  }
  if (a.ok()) ctx.program.paths.push_back(std::move(p));
}

// ------------------------------------------------------------ sets and the rest
void setForm(const ast::Stmt& s, Args& a, FormContext& ctx) {
  SetDef set;
  set.range = a.here();
  auto name = a.word("a set name");
  a.finish("set NAME { … }");
  if (!name) return;
  set.name = *name;
  if (!s.block) {
    ctx.diags.error(
        s.headRange,
        "a set is defined with a block ('set NAME { model …; ground 0 }'); to use one, write "
        "'set NAME' inside the scene block",
        "missing-block");
    return;
  }
  bool ownBackground = false, ownFog = false;
  ModelFileUse* lightsFile = nullptr;  // `lights from "file"`
  SourceRange lightsAt;
  dispatch(s.block.get(), fmt::format("set '{}'", set.name),
           {
               {"model", 0,
                [&](const ast::Stmt&, Args& a) {
                  SetDef::Placed pl;
                  pl.range = a.here();
                  auto m = a.word("a model name");
                  if (!m) return;
                  pl.model = *m;
                  if (a.acceptWord("at"))
                    if (auto v = a.vec3("a position")) pl.at = *v;
                  a.finish("model NAME [at (x, y, z)]");
                  if (a.ok()) set.models.push_back(pl);
                }},
               {"ground", kOnce,
                [&](auto&, Args& a) {
                  if (auto v = a.numberIn("the ground level", -1e6, 1e6)) set.ground = *v;
                  a.finish("ground HEIGHT");
                }},
               {"plan", kOnce,
                [&](auto&, Args& a) {
                  auto p = a.oneOf({"perspective", "parallel"}, "a plan projection");
                  if (p) set.parallelPlan = *p == "parallel";
                  if (a.acceptWord("height"))
                    if (auto h = a.numberIn("the viewer height", 0.001, 1e6)) set.viewerHeight = *h;
                  a.finish("plan perspective|parallel [height H]");
                }},
               {"light", kBinding | kBlock,
                [&](const ast::Stmt& st, Args& a) {
                  if (auto l = lightForm(st, a, ctx)) {
                    for (const auto& other : set.lights)
                      if (other.name == l->name) {
                        ctx.diags.error(
                            l->range,
                            fmt::format("set '{}' already has a light '{}'", set.name, l->name),
                            "duplicate-name");
                        ctx.diags.note(other.range, "first defined here");
                        return;
                      }
                    set.lights.push_back(std::move(*l));
                  }
                }},
               // Appendix A's lighting model: its lights, BCOLOR and FOG (compiler/model_import).
               {"lights", kOnce,
                [&](auto&, Args& a) {
                  if (!a.acceptWord("from")) {
                    a.fail(a.here(), "'lights' expects 'from \"file\"', a model description file",
                           "missing-value");
                    return;
                  }
                  lightsAt = a.here();
                  auto f = a.string("a model description file");
                  a.finish("lights from \"file\"");
                  if (f && a.ok() && ctx.openModelFile)
                    lightsFile = ctx.openModelFile(*f, lightsAt);
                }},
               {"background", kOnce,
                [&](auto&, Args& a) {
                  ownBackground = true;
                  if (auto c = a.rgb("a colour")) set.background = *c;
                  a.finish("background (r, g, b)");
                }},
               {"ambient", kOnce,
                [&](auto&, Args& a) {
                  if (a.peekNumber()) {
                    if (auto v = a.numberIn("the ambient level", 0, 1))
                      set.ambient = Rgb{*v, *v, *v};
                  } else if (auto c = a.rgb("an ambient colour")) {
                    set.ambient = *c;
                  }
                  a.finish("ambient LEVEL or ambient (r, g, b)");
                }},
               {"fog", kOnce,
                [&](auto&, Args& a) {
                  ownFog = true;
                  if (auto v = a.numberIn("fog density", 0, 10)) set.fog = *v;
                  a.finish("fog DENSITY");
                }},
           },
           ctx);
  if (lightsFile) importLights(set, *lightsFile, lightsAt, ownBackground, ownFog, ctx);
  if (define(ctx, set.name, "set", set.range)) ctx.program.sets[set.name] = std::move(set);
}

void windForm(const ast::Stmt&, Args& a, FormContext& ctx) {
  const char* usage =
      "wind force B from ANGLE [ramp N frames] [scale K per frame2|s2] [frames A..B]";
  Wind w;
  w.range = a.stmt().range;
  if (!a.acceptWord("force")) {
    a.fail(a.here(), "'wind' expects 'force B' (Beaufort 0..12)", "missing-value");
    return;
  }
  auto b = a.integer("the Beaufort force", 0, 12);
  if (!b) return;
  w.force = *b;
  if (!a.acceptWord("from")) {
    a.fail(a.here(), "'wind' expects 'from ANGLE', the direction it blows from", "missing-value");
    return;
  }
  auto dir = a.angle("the wind direction");
  if (!dir) return;
  w.from = *dir;
  if (a.acceptWord("ramp")) {
    auto r = a.duration("the tilt ramp");
    if (!r) return;
    w.rampFrames = *r;
  }
  // SPEC §12: the drift's force scale, with its unit like gravity's; the default is
  // kDefaultWindScale (compiler/motion/wind.h).
  if (a.acceptWord("scale")) {
    const auto* v = a.peek();
    auto k = a.number("the wind scale");
    if (!k) return;
    if (*k < 0 || *k > 1e6) {
      a.fail(v->range, fmt::format("the wind scale must be between 0 and 1000000, not {}", v->text),
             "out-of-range");
      return;
    }
    if (!a.acceptWord("per")) {
      a.fail(a.here(),
             fmt::format("the wind scale needs a unit: write 'scale {} per frame2' or 'per s2'",
                         v->text),
             "missing-unit");
      return;
    }
    auto unit = a.oneOf({"frame2", "s2"}, "a unit");
    if (!unit) return;
    double fps = ctx.program.scene.fps;
    w.scale = *unit == "frame2" ? *k : *k / (fps * fps);
  }
  if (a.acceptWord("frames")) {
    auto f = a.frames();
    if (!f) return;
    w.frames = *f;
  }
  a.finish(usage);
  if (a.ok()) ctx.program.winds.push_back(w);
}

void gravityForm(const ast::Stmt& s, Args& a, FormContext& ctx) {
  const auto* v = a.peek();
  auto g = a.number("the acceleration of gravity");
  if (!g) return;
  if (*g < 0 || *g > 1e6) {
    a.fail(v->range, fmt::format("gravity must be between 0 and 1000000, not {}", v->text),
           "out-of-range");
    return;
  }
  if (!a.acceptWord("per")) {
    a.fail(a.here(),
           fmt::format("gravity needs a unit: write 'gravity {} per frame2' or 'per s2'", v->text),
           "missing-unit");
    return;
  }
  auto unit = a.oneOf({"frame2", "s2"}, "a unit");
  if (!unit) return;
  a.finish("gravity G per frame2|s2");
  if (!a.ok()) return;
  if (ctx.program.gravity) {
    ctx.diags.error(s.headRange, "gravity is given twice", "duplicate-property");
    return;
  }
  // Units per second² become units per frame² at the scene's frame rate.
  double fps = ctx.program.scene.fps;
  ctx.program.gravity = *unit == "frame2" ? *g : *g / (fps * fps);
}

void shotsForm(const ast::Stmt& s, Args& a, FormContext& ctx) {
  if (!s.block) {
    ctx.diags.error(s.headRange, "'shots' expects a block: shots { main 1..120 }", "missing-block");
    return;
  }
  a.finish("shots { CAMERA A..B … }");
  for (const auto& st : s.block->stmts) {
    Args sa(st, ctx.diags, Units{ctx.program.scene.fps});
    if (!st.binding.empty() || st.block) {
      sa.fail(st.range, "a shot is 'CAMERA A..B'");
      continue;
    }
    Shot shot;
    shot.camera = st.head;
    shot.range = st.headRange;
    auto f = sa.frames();
    sa.finish("CAMERA A..B");
    if (f && sa.ok()) {
      shot.frames = *f;
      ctx.program.shots.push_back(shot);
    }
  }
}

void renderForm(const ast::Stmt& s, Args& a, FormContext& ctx) {
  a.finish("render { … }");
  RenderSettings& r = ctx.program.render;
  r.range = s.headRange;
  dispatch(s.block.get(), "render",
           {
               {"renderer", kOnce,
                [&](auto&, Args& a) {
                  if (auto w = a.oneOf({"ray", "wire"}, "a renderer")) r.renderer = *w;
                  a.finish("renderer ray|wire");
                }},
               {"samples", kOnce,
                [&](auto&, Args& a) {
                  if (auto n = a.integer("samples per pixel", 1, 1024)) r.samples = *n;
                  a.finish("samples N");
                }},
               {"max_depth", kOnce,
                [&](auto&, Args& a) {
                  if (auto n = a.integer("ray depth", 1, 64)) r.maxDepth = *n;
                  a.finish("max_depth N");
                }},
               {"output", kOnce,
                [&](auto&, Args& a) {
                  if (auto o = a.string("an output file pattern")) r.output = *o;
                  a.finish("output \"out/frame.####.png\"");
                }},
           },
           ctx);
}

}  // namespace

const std::vector<std::string>& topLevelWords() {
  static const std::vector<std::string> words = {
      "import", "scene", "material", "model",   "light", "set",    "cast",      "camera",
      "track",  "path",  "wind",     "gravity", "shots", "render", "collisions"};
  return words;
}

void declare(const ast::Stmt& s, FormContext& ctx) {
  Args a(s, ctx.diags, Units{ctx.program.scene.fps});
  a.setStatementWords(&topLevelWords());
  const std::string& h = s.head;
  auto noBinding = [&]() {
    if (!s.binding.empty()) {
      // Where the name is the first value, show where it goes.
      static const std::set<std::string> named = {"material", "model", "set", "camera", "path"};
      ctx.diags.error(s.bindingRange,
                      named.count(h)
                          ? fmt::format("'{}' does not take a 'name =' binding: write '{} {} …'", h,
                                        h, s.binding)
                          : fmt::format("'{}' does not take a 'name =' binding", h),
                      "unexpected-binding");
      return false;
    }
    return true;
  };
  auto noBlock = [&]() {
    if (s.block) {
      ctx.diags.error(s.block->open, fmt::format("'{}' does not take a block", h),
                      "unexpected-block");
      return false;
    }
    return true;
  };
  if (h == "scene") {
    if (noBinding()) sceneForm(s, a, ctx);
  } else if (h == "material") {
    if (noBinding()) materialForm(s, a, ctx);
  } else if (h == "model") {
    if (noBinding()) modelForm(s, a, ctx);
  } else if (h == "light") {
    if (auto l = lightForm(s, a, ctx))
      if (define(ctx, l->name, "light", l->range)) ctx.program.objects.push_back(std::move(*l));
  } else if (h == "set") {
    if (noBinding()) setForm(s, a, ctx);
  } else if (h == "cast") {
    castForm(s, a, ctx);
  } else if (h == "camera") {
    if (noBinding()) cameraForm(s, a, ctx);
  } else if (h == "track") {
    trackForm(s, a, ctx);
  } else if (h == "path") {
    if (noBinding()) pathForm(s, a, ctx);
  } else if (h == "wind") {
    if (noBinding() && noBlock()) windForm(s, a, ctx);
  } else if (h == "gravity") {
    if (noBinding() && noBlock()) gravityForm(s, a, ctx);
  } else if (h == "shots") {
    if (noBinding()) shotsForm(s, a, ctx);
  } else if (h == "render") {
    if (noBinding()) renderForm(s, a, ctx);
  } else if (h == "collisions") {
    if (noBinding() && noBlock()) {
      if (a.oneOf({"warn"}, "'warn'")) {
        ctx.program.collisionWarnings = true;
        ctx.program.collisionRange = s.range;
      }
      a.finish("collisions warn");
    }
  } else if (h == "display" || h == "primitive") {
    ctx.diags.error(s.headRange, fmt::format("'{}' belongs inside a model block", h), "misplaced");
  } else {
    std::string hint = closestMatch(h, topLevelWords());
    ctx.diags.error(s.headRange,
                    hint.empty()
                        ? fmt::format("unknown statement '{}'", h)
                        : fmt::format("unknown statement '{}'; did you mean '{}'?", h, hint),
                    "unknown-statement");
  }
}

table::CsgOp csgOpOf(ast::Csg::Op op) {
  switch (op) {
    case ast::Csg::Op::Leaf:
      return CsgOp::Leaf;
    case ast::Csg::Op::Union:
      return CsgOp::Union;
    case ast::Csg::Op::Intersection:
      return CsgOp::Intersection;
    case ast::Csg::Op::Difference:
      return CsgOp::Difference;
  }
  return CsgOp::Leaf;
}

}  // namespace ctl
