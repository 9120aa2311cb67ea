// The statement-form engine the entity files in this folder share: a form is a
// head word, the shape of statement it takes (a binding, a block, once only) and
// its handler; dispatch sends one block's statements to their forms and reports
// unknown words and misplaced bindings or blocks once for every context.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "compiler/sema/args.h"
#include "compiler/sema/forms.h"

namespace ctl::forms {

using K = ast::Value::Kind;

enum Shape : unsigned {
  kPlain = 0,
  kBinding = 1,     // `word NAME = …`: the binding is required
  kBlock = 2,       // may have a block
  kOnce = 4,        // at most once in its block
  kOwnName = 8,     // may have a binding; the form reports a missing one with its own usage
  kNameFirst = 16,  // the name is the first value: a binding is shown where the name goes
  kHidden = 32,     // not offered as a word here (it belongs in another context)
};

// A form is the one source of what its statement is: the word, the shape, the usage
// line its errors quote (Args::finish), and the one-line doc that `ctl help forms`
// and docs/language.md §12 show (formDocs).
struct Form {
  std::string word;
  unsigned shape;
  std::string usage;  // `lens ANGLE`: how the statement is written
  std::string doc;    // what it means, in one line
  std::function<void(const ast::Stmt&, Args&)> handle;
};

// One block's statements, each to its form; unknown words and misplaced
// bindings or blocks are reported here, once for every context.
void dispatch(const ast::Block* block, const std::string& where, const std::vector<Form>& forms,
              FormContext& ctx);

// Whether a statement's block forms are needed: it has a block, or the catalogue
// (formDocs) is being read. A generated crowd's blockless statements then build none.
inline bool needsForms(const ast::Stmt& s, const FormContext& ctx) {
  return s.block || ctx.catalogue;
}

// Enters `name` in the one namespace of named entities; reports a second definition.
bool define(FormContext& ctx, const std::string& name, const std::string& kind,
            const SourceRange& at);

// The top-level statements, one file per entity: scene.cpp, model.cpp (materials
// and models), objects.cpp (cameras, cast members, lights), paths.cpp (tracks and
// paths), world.cpp (sets, wind, gravity, shots, render, collisions); the top
// level goes through dispatch too (dispatch.cpp).
void sceneForm(const ast::Stmt& s, Args& a, FormContext& ctx);
void materialForm(const ast::Stmt& s, Args& a, FormContext& ctx);
void modelForm(const ast::Stmt& s, Args& a, FormContext& ctx);
void cameraForm(const ast::Stmt& s, Args& a, FormContext& ctx);
void castForm(const ast::Stmt& s, Args& a, FormContext& ctx);
std::optional<decl::Object> lightForm(const ast::Stmt& s, Args& a, FormContext& ctx);
void trackForm(const ast::Stmt& s, Args& a, FormContext& ctx);
void pathForm(const ast::Stmt& s, Args& a, FormContext& ctx);
void setForm(const ast::Stmt& s, Args& a, FormContext& ctx);
void windForm(const ast::Stmt& s, Args& a, FormContext& ctx);
void gravityForm(const ast::Stmt& s, Args& a, FormContext& ctx);
void shotsForm(const ast::Stmt& s, Args& a, FormContext& ctx);
void renderForm(const ast::Stmt& s, Args& a, FormContext& ctx);
void collisionsForm(const ast::Stmt& s, Args& a, FormContext& ctx);

}  // namespace ctl::forms
