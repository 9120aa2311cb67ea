// The form engine (form.h) and the top level: each top-level statement to its
// form in compiler/sema/forms/.
#include "compiler/sema/forms/form.h"

#include <fmt/format.h>

#include <filesystem>
#include <map>
#include <set>

#include "compiler/syntax/spelling.h"

namespace ctl {
namespace forms {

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

}  // namespace forms

using namespace forms;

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

}  // namespace ctl
