// The form engine (form.h) and the top level, which goes through the same engine:
// each top-level statement to its form in compiler/sema/forms/.
#include <fmt/format.h>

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
      {"import", kPlain,
       [&ctx](const ast::Stmt& s, Args&) {
         // The loader reads every import before any statement is interpreted.
         ctx.diags.error(s.headRange, "'import' is read by the loader, not here",
                         DiagCode::Misplaced);
       }},
      {"scene", kBlock, to(sceneForm)},
      {"material", kBlock | kNameFirst, to(materialForm)},
      {"model", kBlock | kNameFirst, to(modelForm)},
      {"light", kBlock | kOwnName,
       [&ctx](const ast::Stmt& s, Args& a) {
         if (auto l = lightForm(s, a, ctx))
           if (define(ctx, l->name, "light", l->range))
             ctx.program.objects.push_back(std::move(*l));
       }},
      {"set", kBlock | kNameFirst, to(setForm)},
      {"cast", kBlock | kOwnName, to(castForm)},
      {"camera", kBlock | kNameFirst, to(cameraForm)},
      {"track", kBlock | kOwnName, to(trackForm)},
      {"path", kBlock | kNameFirst, to(pathForm)},
      {"wind", kPlain, to(windForm)},
      {"gravity", kPlain, to(gravityForm)},
      {"shots", kBlock, to(shotsForm)},
      {"render", kBlock, to(renderForm)},
      {"collisions", kPlain, to(collisionsForm)},
      {"display", kHidden | kOwnName | kBlock, misplaced},
      {"primitive", kHidden | kOwnName | kBlock, misplaced},
  };
}

}  // namespace

void dispatch(const ast::Block* block, const std::string& where, const std::vector<Form>& forms,
              FormContext& ctx) {
  if (ctx.vocabulary) {
    // The context without its entity's name: "camera 'main'" is "camera".
    auto& words = (*ctx.vocabulary)[where.substr(0, where.find(" '"))];
    for (const auto& w : wordsOf(forms)) words.insert(w);
  }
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
    FormContext ctx{program, diags, names, "", false, {}, nullptr};
    return wordsOf(topLevelForms(ctx));
  }();
  return words;
}

std::map<std::string, std::set<std::string>> formVocabulary() {
  // A script that reaches every block of every form (each type of light); the
  // forms record their words as they dispatch.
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
  std::map<std::string, std::set<std::string>> vocabulary;
  SourceFile file("probe.ctl", kEveryContext);
  Diagnostics diags;
  ast::File tree = parse(file, diags);
  Program program;
  std::map<std::string, Declaration> names;
  FormContext ctx{program, diags, names, "", false, {}, &vocabulary};
  for (const auto& s : tree.stmts) declare(s, ctx);
  for (const auto& w : topLevelWords()) vocabulary["top level"].insert(w);
  return vocabulary;
}

void declare(const ast::Stmt& s, FormContext& ctx) {
  std::map<std::string, SourceRange> seen;  // no top-level form is kOnce
  dispatchOne(s, "", topLevelForms(ctx), topLevelWords(), seen, ctx);
}

}  // namespace ctl
