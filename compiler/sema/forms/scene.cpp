// The scene statement: its number, frames, frame rate, field, width and set.
#include <cmath>

#include "compiler/sema/forms/form.h"
#include "table/limits.h"

namespace ctl {
// The ranges are the table's (table/limits.h): a table reader accepts what a script may say.
using table::kMaxFieldPart;
using table::kMaxFps;
using table::kMaxFrame;
using table::kMaxSceneNumber;
using table::kMaxWidth;
using table::kMinFps;
using table::kMinWidth;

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
  a.finish();
  // sc.fps is already this scene's frame rate: sceneFps read it before any statement.
  dispatch(s.block.get(), "scene",
           {
               {"number", kOnce, "number N", "the scene's number in the film",
                [&](auto&, Args& a) {
                  if (auto n = a.integer("the scene number", 0, kMaxSceneNumber)) sc.number = *n;
                  a.finish();
                }},
               {"start", kOnce, "start FRAME", "the scene's first frame",
                [&](auto&, Args& a) {
                  if (auto n = a.integer("the initial frame", 0, kMaxFrame)) sc.start = *n;
                  a.finish();
                }},
               {"end", kOnce, "end FRAME",
                "the scene's last frame (default: the last frame any motion reaches)",
                [&](auto&, Args& a) {
                  if (auto n = a.integer("the last frame", 0, kMaxFrame)) sc.end = *n;
                  a.finish();
                }},
               {"fps", kOnce, "fps N", "frames per second, for times given in seconds (default 25)",
                [&](auto&, Args& a) {
                  if (auto n = a.numberIn("the frame rate", kMinFps, kMaxFps)) sc.fps = *n;
                  a.finish();
                }},
               {"field", kOnce, "field H:W",
                "the picture's height to width ratio, as a field guide gives it (§4.5)",
                [&](const ast::Stmt& st, Args& a) {
                  const auto* v = a.peek();
                  if (!v || v->kind != K::Ratio) {
                    a.fail(v ? v->range : st.headRange, "'field' expects a ratio such as 36:50");
                    return;
                  }
                  if (v->number < 1 || v->second < 1 || v->number != std::floor(v->number) ||
                      v->second != std::floor(v->second) || v->number > kMaxFieldPart ||
                      v->second > kMaxFieldPart) {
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
               {"width", kOnce, "width PIXELS", "the picture's width in pixels",
                [&](auto&, Args& a) {
                  if (auto n = a.integer("the image width", kMinWidth, kMaxWidth)) sc.width = *n;
                  a.finish();
                }},
               {"set", kOnce, "set NAME", "the set the scene is played in",
                [&](const ast::Stmt&, Args& a) {
                  sc.setRange = a.here();
                  if (auto w = a.word("the name of a set")) sc.set = *w;
                  a.finish();
                }},
               {"double_framing", kOnce, "double_framing",
                "computes every other frame and shows each twice (§5.4.4)",
                [&](auto&, Args& a) {
                  sc.doubleFraming = true;
                  a.finish();
                }},
               {"sudden_halt", kOnce, "sudden_halt SPEED",
                "the speed (units a frame) above which stopping dead is warned (§3.6.1)",
                [&](auto&, Args& a) {
                  // §3.6.1 (iv): units a frame above which stopping dead is warned.
                  if (auto v = a.numberIn("the sudden-halt speed (units a frame)", 0, 1e6))
                    sc.suddenHalt = *v;
                  a.finish();
                }},
           },
           ctx);
}

}  // namespace ctl::forms
