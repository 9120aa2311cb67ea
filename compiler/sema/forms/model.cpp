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
                           DiagCode::MissingUnit);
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
                  if (auto f = a.string("an image file name"))
                    m.texture = scriptPath(ctx.directory, *f);
                  a.finish("texture \"file.png\"");
                }},
           },
           ctx);
  if (meetsImportedMaterial(m, ctx)) return;  // a model file gave it first
  if (define(ctx, m.name, "material", m.range)) ctx.program.materials[m.name] = std::move(m);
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
    if (f) m.sourceFile = scriptPath(ctx.directory, *f);
    a.finish("model NAME from \"file\"");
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
  a.finish("model NAME { primitive …; display … made_of … }");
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
    a.finish("display SHAPE made_of MATERIAL");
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
