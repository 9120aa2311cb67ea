// The form engine (form.h) and the top level, which goes through the same engine:
// each top-level statement to its form in compiler/sema/forms/.
#include <fmt/format.h>

#include <algorithm>
#include <map>

#include "compiler/sema/forms/form.h"
#include "compiler/syntax/parse.h"
#include "compiler/syntax/spelling.h"

namespace ctl {
namespace forms {
namespace {

// The words a context offers: for "did you mean" and to read a leftover word as
// a missing separator.
std::vector<std::string> wordsOf(const std::vector<Form>& forms) {
  std::vector<std::string> words;
  for (const auto& f : forms)
    if (!(f.shape & kHidden)) words.push_back(f.word);
  return words;
}

// One statement to its form. `where` names the context ("" at the top level).
void dispatchOne(const ast::Stmt& s, const std::string& where, const std::vector<Form>& forms,
                 const std::vector<std::string>& words, std::map<std::string, SourceRange>& seen,
                 FormContext& ctx) {
  const Form* form = nullptr;
  for (const auto& f : forms)
    if (f.word == s.head) form = &f;
  if (!form) {
    std::string hint = closestMatch(s.head, words);
    std::string in = where.empty() ? "" : " in " + where;
    ctx.diags.error(s.headRange,
                    hint.empty() ? fmt::format("unknown statement '{}'{}", s.head, in)
                                 : fmt::format("unknown statement '{}'{}; did you mean '{}'?",
                                               s.head, in, hint),
                    DiagCode::UnknownStatement);
    return;
  }
  if (!s.binding.empty() && !(form->shape & (kBinding | kOwnName))) {
    // Where the name is the first value, show where it goes.
    ctx.diags.error(s.bindingRange,
                    form->shape & kNameFirst
                        ? fmt::format("'{}' does not take a 'name =' binding: write '{} {} …'",
                                      s.head, s.head, s.binding)
                        : fmt::format("'{}' does not take a 'name =' binding", s.head),
                    DiagCode::UnexpectedBinding);
    return;
  }
  if ((form->shape & kBinding) && s.binding.empty()) {
    ctx.diags.error(s.headRange,
                    fmt::format("'{}' needs a name: write '{} NAME = …'", s.head, s.head),
                    DiagCode::MissingName);
    return;
  }
  if (s.block && !(form->shape & kBlock)) {
    ctx.diags.error(s.block->open, fmt::format("'{}' does not take a block", s.head),
                    DiagCode::UnexpectedBlock);
    return;
  }
  if (form->shape & kOnce) {
    auto [it, fresh] = seen.emplace(s.head, s.headRange);
    if (!fresh) {
      ctx.diags.error(s.headRange, fmt::format("'{}' is given twice in {}", s.head, where),
                      DiagCode::DuplicateProperty);
      ctx.diags.note(it->second, "first given here");
      return;
    }
  }
  Args args(s, ctx.diags, Units{ctx.program.scene.fps});
  args.setStatementWords(&words);
  args.setUsage(form->usage);
  form->handle(s, args);
}

// The top-level statements (`import` is read by the loader, compiler/sema/check.cpp).
std::vector<Form> topLevelForms(FormContext& ctx) {
  auto to = [&ctx](void (*form)(const ast::Stmt&, Args&, FormContext&)) {
    return [&ctx, form](const ast::Stmt& s, Args& a) { form(s, a, ctx); };
  };
  auto misplaced = [&ctx](const ast::Stmt& s, Args&) {
    ctx.diags.error(s.headRange, fmt::format("'{}' belongs inside a model block", s.head),
                    DiagCode::Misplaced);
  };
  return {
      {"import", kPlain, "import \"file.ctl\"",
       "reads another file's definitions first (a stdlib name or a relative path)",
       [&ctx](const ast::Stmt& s, Args&) {
         // The loader reads every import before any statement is interpreted.
         ctx.diags.error(s.headRange, "'import' is read by the loader, not here",
                         DiagCode::Misplaced);
       }},
      {"scene", kBlock, "scene \"title\" { … }",
       "the scene: its number, frames, frame rate, field, width and set", to(sceneForm)},
      {"material", kBlock | kNameFirst, "material NAME { … }",
       "a surface: colour, reflection, transparency, refraction, texture", to(materialForm)},
      {"model", kBlock | kNameFirst,
       "model NAME { primitive …; display … made_of … }  or  model NAME from \"file\"",
       "a shape made of primitives (CSG), or read from an Appendix A file", to(modelForm)},
      {"light", kBlock | kOwnName, "light NAME = point|infinite|spot { … }",
       "a light that can move and change while the scene runs",
       [&ctx](const ast::Stmt& s, Args& a) {
         if (auto l = lightForm(s, a, ctx))
           if (define(ctx, l->name, "light", l->range))
             ctx.program.objects.push_back(std::move(*l));
       }},
      {"set", kBlock | kNameFirst, "set NAME { … }",
       "a stage: the models placed in it, its ground, lights, background and fog", to(setForm)},
      {"cast", kBlock | kOwnName, "cast NAME = MODEL { … }",
       "a cast member: a model that moves, with its keyed parameters", to(castForm)},
      {"camera", kBlock | kNameFirst, "camera NAME { … }",
       "a camera: where it stands, where it looks, its lens", to(cameraForm)},
      {"track", kBlock | kOwnName,
       "track NAME = polyline|bspline|freehand (x, z) (x, z) … [closed] { … }  or  track NAME = "
       "circle center (x, z) radius R [start ANGLE] [clockwise|anticlockwise]",
       "a line on the ground plane that objects move along (§3.2)", to(trackForm)},
      {"path", kBlock | kNameFirst,
       "path OBJECT on TRACK [from frame N] { segments }  or  path OBJECT follows OBJECT [lag "
       "N frames]",
       "how an object moves along a track: its motion segments (§3.3)", to(pathForm)},
      {"wind", kPlain,
       "wind force B from ANGLE [ramp N frames] [scale K per frame2|s2] [frames A..B]",
       "a wind of Beaufort force B that leans and drifts the cast (§3.6)", to(windForm)},
      {"gravity", kPlain, "gravity G per frame2|s2", "the acceleration of falls and throws",
       to(gravityForm)},
      {"shots", kBlock, "shots { CAMERA A..B … }", "the shot list: which camera films which frames",
       to(shotsForm)},
      {"render", kBlock, "render { … }",
       "how frames are rendered: renderer, samples, depth, output", to(renderForm)},
      {"collisions", kPlain, "collisions warn",
       "warns where two cast members' bounding spheres overlap", to(collisionsForm)},
      {"display", kHidden | kOwnName | kBlock, "", "", misplaced},
      {"primitive", kHidden | kOwnName | kBlock, "", "", misplaced},
  };
}

// Adds a block's forms to the catalogue under `context`, once each; a form that
// only redirects (a spot light's word on a point light) gives way to the real one.
void addToCatalogue(std::vector<FormDoc>& docs, const std::string& context,
                    const std::vector<Form>& forms) {
  for (const auto& f : forms) {
    if (f.shape & kHidden) continue;
    auto it = std::find_if(docs.begin(), docs.end(), [&](const FormDoc& d) {
      return d.context == context && d.word == f.word;
    });
    if (it == docs.end())
      docs.push_back({context, f.word, f.usage, f.doc});
    else if (it->usage.empty())
      *it = {context, f.word, f.usage, f.doc};
  }
}

}  // namespace

void dispatch(const ast::Block* block, const std::string& where, const std::vector<Form>& forms,
              FormContext& ctx) {
  // The context without its entity's name: "camera 'main'" is "camera".
  if (ctx.catalogue) addToCatalogue(*ctx.catalogue, where.substr(0, where.find(" '")), forms);
  if (!block) return;
  std::map<std::string, SourceRange> seen;
  std::vector<std::string> words = wordsOf(forms);
  for (const auto& s : block->stmts) dispatchOne(s, where, forms, words, seen, ctx);
}

bool define(FormContext& ctx, const std::string& name, const std::string& kind,
            const SourceRange& at) {
  auto [it, fresh] = ctx.names.emplace(name, Declaration{kind, at});
  if (!fresh) {
    ctx.diags.error(at, fmt::format("'{}' is already defined (as a {})", name, it->second.kind),
                    DiagCode::DuplicateName);
    ctx.diags.note(it->second.range, "first defined here");
    return false;
  }
  return true;
}

}  // namespace forms

using namespace forms;

const std::vector<std::string>& topLevelWords() {
  static const std::vector<std::string> words = [] {
    // The forms' handlers are not called: only their words are read.
    Program program;
    Diagnostics diags;
    std::map<std::string, Declaration> names;
    FormContext ctx{program, diags, names, "", false, {}, nullptr, {}};
    return wordsOf(topLevelForms(ctx));
  }();
  return words;
}

std::vector<FormDoc> formDocs() {
  // A script that reaches every block of every form (each type of light); the
  // forms add themselves as they dispatch.
  static const char* const kEveryContext = R"(scene "probe" { start 1; end 10 }
material m {}
model x {
  primitive p = sphere {}
  display p made_of m
}
set s { ground 0 }
light a = point {}
light b = infinite {}
light c = spot {}
cast t = x {}
camera v {}
track r = bspline (0, 0) (1, 1) {}
path t on r { hold 1 frames }
render {}
)";
  std::vector<FormDoc> docs;
  SourceFile file("probe.ctl", kEveryContext);
  Diagnostics diags;
  ast::File tree = parse(file, diags);
  Program program;
  std::map<std::string, Declaration> names;
  FormContext ctx{program, diags, names, "", false, {}, &docs, {}};
  addToCatalogue(docs, "top level", topLevelForms(ctx));
  for (const auto& s : tree.stmts) declare(s, ctx);
  return docs;
}

std::map<std::string, std::set<std::string>> formVocabulary() {
  std::map<std::string, std::set<std::string>> vocabulary;
  for (const auto& d : formDocs()) vocabulary[d.context].insert(d.word);
  return vocabulary;
}

void declare(const ast::Stmt& s, FormContext& ctx) {
  std::map<std::string, SourceRange> seen;  // no top-level form is kOnce
  if (!ctx.topLevelForms)
    ctx.topLevelForms = std::make_shared<const std::vector<Form>>(topLevelForms(ctx));
  dispatchOne(s, "", *ctx.topLevelForms, topLevelWords(), seen, ctx);
}

}  // namespace ctl
