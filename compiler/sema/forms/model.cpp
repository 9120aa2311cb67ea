// Materials and models: a model's primitives and its displays (a CSG shape made
// of a material), or a model read from an Appendix A file.
#include <fmt/format.h>

#include <map>

#include "compiler/sema/csg_names.h"
#include "compiler/sema/forms/form.h"
#include "compiler/sema/model_import.h"
#include "compiler/sema/script_path.h"

namespace ctl::forms {
using namespace decl;
namespace {

void primitiveForm(const ast::Stmt& s, Args& a, FormContext& ctx, Model& model,
                   std::map<std::string, SourceRange>& local) {
  Primitive p;
  p.name = s.binding;
  p.range = s.bindingRange;
  auto kind = a.oneOf(table::shapeWords(), "a primitive");
  a.finish();
  if (!kind) return;
  p.shape = *table::shapeNamed(*kind);
  if (needsForms(s, ctx))
    dispatch(s.block.get(), fmt::format("primitive '{}'", p.name),
             {
                 {"center", kOnce, "center (x, y, z)", "the primitive's centre in the model",
                  [&](auto&, Args& a) {
                    if (auto v = a.vec3("a centre")) p.centre = *v;
                    a.finish();
                  }},
                 {"rotation", kOnce, "rotation (x, y, z) deg",
                  "the primitive's rotation about x, y and z, in degrees",
                  [&](auto&, Args& a) {
                    const auto* at = a.peek();
                    auto v = a.vec3("rotation angles");
                    if (!v) return;
                    if (!a.acceptWord("deg")) {
                      a.fail(at->range, "rotation angles need a unit: write (x, y, z) deg",
                             DiagCode::MissingUnit);
                      return;
                    }
                    p.rotation = *v;
                    a.finish();
                  }},
                 {"scale", kOnce, "scale S  or  scale (sx, sy, sz)",
                  "the primitive's size: uniform, or along x, y and z",
                  [&](auto&, Args& a) {
                    if (auto v = a.scaleValue("scale")) p.scale = *v;
                    a.finish();
                  }},
                 {"tube", kOnce, "tube RADIUS", "a torus' tube radius, as a fraction of its radius",
                  [&](auto&, Args& a) {
                    if (p.shape != table::Shape::Torus) {
                      a.fail(a.stmt().headRange,
                             "'tube' is the radius of a torus' tube; this is not a torus");
                      return;
                    }
                    if (auto v = a.numberIn("tube radius", 0.001, 0.999)) p.tube = *v;
                    a.finish();
                  }},
             },
             ctx);
  auto [it, fresh] = local.emplace(p.name, p.range);
  if (!fresh) {
    ctx.diags.error(
        p.range, fmt::format("primitive '{}' is already defined in model '{}'", p.name, model.name),
        DiagCode::DuplicateName);
    ctx.diags.note(it->second, "first defined here");
    return;
  }
  model.primitives.push_back(std::move(p));
}

}  // namespace

void materialForm(const ast::Stmt& s, Args& a, FormContext& ctx) {
  Material m;
  m.range = a.here();
  auto name = a.word("a material name");
  a.finish();
  if (!name) return;
  m.name = *name;
  auto unit = [&](const char* word, double& field, const char* doc) {
    return Form{word, kOnce, fmt::format("{} 0..1", word), doc, [&field, word](auto&, Args& a) {
                  if (auto v = a.numberIn(word, 0, 1)) field = *v;
                  a.finish();
                }};
  };
  dispatch(s.block.get(), fmt::format("material '{}'", m.name),
           {
               {"color", kOnce, "color (r, g, b)", "the material's colour",
                [&](auto&, Args& a) {
                  if (auto c = a.rgb("a colour")) m.colour = *c;
                  a.finish();
                }},
               unit("surface", m.surface, "how much light the surface scatters"),
               unit("reflection", m.reflection, "how glossy the highlights are"),
               unit("mirror", m.mirror, "how much the surface mirrors its surroundings"),
               unit("translucency", m.translucency, "how much light passes through"),
               {"atten_rate", kOnce, "atten_rate RATE",
                "how fast light fades inside a translucent material",
                [&](auto&, Args& a) {
                  if (auto v = a.numberIn("attenuation rate", 0, 1000)) m.attenRate = *v;
                  a.finish();
                }},
               {"refraction", kOnce, "refraction INDEX",
                "the refractive index of a translucent material",
                [&](auto&, Args& a) {
                  if (auto v = a.numberIn("refraction index", 1, 5)) m.refraction = *v;
                  a.finish();
                }},
               {"texture", kOnce, "texture \"file.png\"", "an image wrapped on the surface",
                [&](auto&, Args& a) {
                  if (auto f = a.string("an image file name"))
                    m.texture = scriptPath(ctx.directory, *f);
                  a.finish();
                }},
           },
           ctx);
  if (meetsImportedMaterial(m, ctx)) return;  // a model file gave it first
  if (define(ctx, m.name, "material", m.range)) ctx.program.materials[m.name] = std::move(m);
}

// The display form's usage: its statements are read after the model's primitives.
constexpr const char* kDisplayUsage = "display SHAPE made_of MATERIAL";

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
    if (f) m.sourceFile = scriptPath(ctx.directory, *f);
    a.finish();
    if (s.block) {
      ctx.diags.error(s.block->open, "a model read from a file has no block",
                      DiagCode::UnexpectedBlock);
      return;
    }
    if (!f || !a.ok() || !define(ctx, m.name, "model", m.range)) return;
    if (ModelFileUse* use = ctx.openModelFile ? ctx.openModelFile(*f, fileAt) : nullptr)
      importModel(m, *use, fileAt, ctx);
    ctx.program.models[m.name] = std::move(m);
    return;
  }
  a.finish();
  if (!s.block) {
    ctx.diags.error(s.headRange,
                    fmt::format("model '{}' needs a block of primitives and displays", m.name),
                    DiagCode::MissingBlock);
    return;
  }
  std::map<std::string, SourceRange> local;
  std::vector<const ast::Stmt*> displays;
  size_t errorsBefore = ctx.diags.errorCount();
  dispatch(s.block.get(), fmt::format("model '{}'", m.name),
           {
               {"primitive", kBinding | kBlock,
                "primitive NAME = sphere|cube|… { center …; rotation …; scale … }",
                "a shape to build the model from: sphere, cube, cylinder, cone, torus, …",
                [&](const ast::Stmt& st, Args& a) { primitiveForm(st, a, ctx, m, local); }},
               {"display", kPlain, kDisplayUsage,
                "shows a CSG combination of the primitives (+ union, * intersection, - difference) "
                "in a material",
                [&](const ast::Stmt& st, Args&) { displays.push_back(&st); }},
           },
           ctx);
  bool primitiveErrors = ctx.diags.errorCount() > errorsBefore;
  // Displays after all primitives, so a display may name one defined below it.
  for (const ast::Stmt* st : displays) {
    Args a(*st, ctx.diags, Units{ctx.program.scene.fps});
    a.setUsage(kDisplayUsage);
    if (!a.acceptWord("made_of")) {
      // `display a - made_of red` reads 'made_of' as the operand of '-'.
      const ast::Csg* last = st->csg.get();
      while (last && last->right) last = last->right.get();
      if (last && last->op == ast::Csg::Op::Leaf && last->name == "made_of")
        a.fail(last->range,
               last == st->csg.get()
                   ? "'display' needs a shape before 'made_of'"
                   : "the shape ends with an operator: a primitive is missing before 'made_of'",
               DiagCode::MissingValue);
      else
        a.fail(a.here(), "'display' expects 'made_of MATERIAL' after the shape",
               DiagCode::MissingValue);
      continue;
    }
    ModelPart part;
    part.range = st->range;
    part.materialRange = a.here();
    auto mat = a.word("a material name");
    a.finish();
    if (!mat || !st->csg) continue;
    part.material = *mat;
    bool ok = true;
    csgFromNames(*st->csg, m, part.shape, ctx.diags, ok, primitiveErrors);
    if (ok) m.parts.push_back(std::move(part));
  }
  if (m.parts.empty() && !displays.size())
    ctx.diags.error(
        m.range,
        fmt::format("model '{}' displays nothing: add 'display SHAPE made_of MATERIAL'", m.name),
        DiagCode::EmptyModel);
  if (define(ctx, m.name, "model", m.range)) ctx.program.models[m.name] = std::move(m);
}

}  // namespace ctl::forms
