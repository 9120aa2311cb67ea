// The scene statement: its number, frames, frame rate, field, width and set.
#include <cmath>

#include "compiler/sema/forms/form.h"
#include "table/limits.h"

namespace ctl {

// The frame rate's range (table/limits.h) is the one for the `fps` statement and
// for reading it early.
using table::kMaxFps;
using table::kMinFps;

std::optional<double> sceneFps(const ast::Stmt& scene) {
  if (scene.head != "scene" || !scene.block) return {};
  for (const auto& st : scene.block->stmts)
    if (st.head == "fps") {
      if (st.values.size() == 1 && st.values[0].kind == ast::Value::Kind::Number &&
          st.values[0].number >= kMinFps && st.values[0].number <= kMaxFps)
        return st.values[0].number;
      return {};  // the fps form reports it
    }
  return {};
}

}  // namespace ctl

namespace ctl::forms {
using namespace decl;

void sceneForm(const ast::Stmt& s, Args& a, FormContext& ctx) {
  Scene& sc = ctx.program.scene;
  if (ctx.sceneSeen) {
    ctx.diags.error(s.headRange, "a script has one 'scene' statement", DiagCode::DuplicateScene);
    ctx.diags.note(sc.range, "the scene is first given here");
    return;
  }
  ctx.sceneSeen = true;
  sc.range = s.headRange;
  if (a.peek() && a.peek()->kind == K::String) sc.title = *a.string("a title");
  a.finish("scene \"title\" { … }");
  // sc.fps is already this scene's frame rate: sceneFps read it before any statement.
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
                  if (auto n = a.numberIn("the frame rate", kMinFps, kMaxFps)) sc.fps = *n;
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
                           DiagCode::ExtraValue);
                }},
               {"width", kOnce,
                [&](auto&, Args& a) {
                  if (auto n = a.integer("the image width", table::kMinWidth, table::kMaxWidth)) sc.width = *n;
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

}  // namespace ctl::forms
