#include "lsp/hover.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "compiler/syntax/diagnostic_codes.h"
#include "lsp/position.h"

namespace ctl::lsp {

namespace {

bool sameRange(const SourceRange& a, const SourceRange& b) {
  return a.file == b.file && a.line == b.line && a.col == b.col && a.endLine == b.endLine &&
         a.endCol == b.endCol;
}

std::string sourceLine(const SourceRange& r) {
  if (!r.valid()) return "";
  std::string_view line = r.file->line(r.line);
  size_t b = line.find_first_not_of(" \t");
  line = b == std::string_view::npos ? std::string_view{} : line.substr(b);
  if (line.size() > 200) return std::string(line.substr(0, 200)) + " …";
  return std::string(line);
}

std::string where(const SourceRange& r) {
  return r.valid() ? fmt::format("{}:{}", r.file->path, r.line) : "";
}

std::string keywordSection(const KeywordDoc& k) {
  std::string out = fmt::format("**{}** — {}", k.word, k.doc);
  if (!k.usage.empty()) out += fmt::format("\n\n```ctl\n{}\n```", k.usage);
  return out;
}

std::string definitionSection(const Symbol& sym) {
  return fmt::format("**{}** `{}`\n\n```ctl\n{}\n```\ndefined at {}", sym.kind, sym.name,
                     sourceLine(sym.stmt->range), where(sym.nameRange));
}

// The rows of one object, by frame.
std::map<int, const table::Row*> rowsOf(const table::Table& t, const std::string& name) {
  std::map<int, const table::Row*> out;
  int code = 0;
  for (const auto& o : t.objects)
    if (o.name == name) code = o.code;
  for (const auto& r : t.rows)
    if (r.object == code) out[r.frame] = &r;
  return out;
}

double groundStep(const std::map<int, const table::Row*>& rows, int frame) {
  auto a = rows.find(frame - 1), b = rows.find(frame);
  if (a == rows.end() || b == rows.end()) return 0;
  return std::hypot(b->second->position[0] - a->second->position[0],
                    b->second->position[2] - a->second->position[2]);
}

std::string methodUsed(const decl::Path& path, const decl::Segment& seg, const PlannedScene& plan) {
  using decl::SegmentMethod;
  using decl::SegmentStyle;
  for (const auto& d : plan.diags.all())
    if (d.code == diagCodeInfo(DiagCode::LawRejected).code && sameRange(d.range, seg.range))
      return "trigonometric: the law asked for would reverse the object (law-rejected, §3.4.3)";
  switch (seg.style) {
    case SegmentStyle::Hold:
      return "hold: no motion";
    case SegmentStyle::Constant:
      return "constant speed (§3.3.1)";
    case SegmentStyle::Fair:
      return "sinusoidal fairing (§3.4.2)";
    default:
      break;
  }
  std::string curve;
  switch (seg.method) {
    case SegmentMethod::Default:
    case SegmentMethod::Trig:
      curve = "trigonometric (§3.4.1)";
      break;
    case SegmentMethod::Law:
      curve = "the law of constant acceleration (§3.4.3)";
      break;
    case SegmentMethod::Arithmetic:
      curve = "arithmetic progression (§3.4.4)";
      break;
    case SegmentMethod::Fairing:
      curve = "sinusoidal fairing (§3.4.2)";
      break;
  }
  // As plan.cpp plans it: the mass facility takes a path's accelerations and
  // decelerations that give no end of their own.
  if (path.mass && seg.end.kind == decl::SegmentEnd::Kind::None)
    return fmt::format("the mass facility, method {} (§3.5), on the {} curve",
                       path.massMethod == decl::Path::MassMethod::A ? "A" : "B", curve);
  return curve;
}

std::optional<std::string> segmentSection(Analysis& a, const ast::Stmt& s) {
  if (!a.program) return {};
  const decl::Path* path = nullptr;
  const decl::Segment* seg = nullptr;
  for (const auto& p : a.program->paths)
    for (const auto& g : p.segments)
      if (sameRange(g.range, s.range)) path = &p, seg = &g;
  if (!seg) return {};
  const PlannedScene* plan = a.planned();
  if (!plan) return "planned result: none (the scene does not plan; see the diagnostics)";
  auto origins = plan->provenance.objects.end();
  for (const auto& o : plan->table->objects)
    if (o.name == path->object) origins = plan->provenance.objects.find(o.code);
  std::vector<int> frames;
  if (origins != plan->provenance.objects.end())
    if (auto pos = origins->second.find("position"); pos != origins->second.end())
      for (size_t i = 0, onTrack = 0; i < pos->second.size(); ++i) {
        const Origin& o = pos->second[i];
        if (o.detail.find("along the track") == std::string::npos) continue;
        // The path's first frame is its start location, before any segment moves it.
        if (onTrack++ == 0) continue;
        if (sameRange(o.at, seg->range)) frames.push_back(plan->provenance.firstFrame + int(i));
      }
  std::string method = methodUsed(*path, *seg, *plan);
  if (frames.empty())
    return fmt::format("**planned**: no frames of its own in the scene\n\nmethod: {}", method);
  auto rows = rowsOf(*plan->table, path->object);
  double distance = 0;
  for (int f : frames) distance += groundStep(rows, f);
  return fmt::format(
      "**planned** for `{}`: frames {}..{} ({} frames), distance {:.3f}\n\n"
      "speed in {:.3f}, out {:.3f} (units a frame)\n\nmethod: {}",
      path->object, frames.front(), frames.back(), frames.size(), distance,
      groundStep(rows, frames.front() - 1), groundStep(rows, frames.back()), method);
}

std::optional<double> paramValue(decl::Param p, const table::Row& r) {
  using decl::Param;
  switch (p) {
    case Param::Height:
      return r.position[1];
    case Param::Heading:
      return r.heading;
    case Param::Tilt:
      return r.tilt;
    case Param::Zoom:
      return r.zoom;
    case Param::Screen:
      return r.screen;
    case Param::Intensity:
      return r.intensity;
    case Param::Scale:
      return r.scale;
    case Param::Squash:
      return r.squash;
    default:
      return {};  // colour, pose, position: several values, shown by `ctl status`
  }
}

std::optional<std::string> keySection(Analysis& a, const ast::Stmt& s) {
  if (!a.program) return {};
  const decl::Object* object = nullptr;
  const decl::Key* key = nullptr;
  for (const auto& o : a.program->objects)
    for (const auto& k : o.keys)
      if (sameRange(k.range, s.range)) object = &o, key = &k;
  if (!key) return {};
  const PlannedScene* plan = a.planned();
  if (!plan) return {};
  auto rows = rowsOf(*plan->table, object->name);
  std::vector<double> values;
  for (int f = key->frames.first; f <= key->frames.last; ++f)
    if (auto it = rows.find(f); it != rows.end())
      if (auto v = paramValue(key->param, *it->second)) values.push_back(*v);
  std::string frames = key->frames.first == key->frames.last
                           ? fmt::format("frame {}", key->frames.first)
                           : fmt::format("frames {}..{}", key->frames.first, key->frames.last);
  if (values.empty())
    return fmt::format("**planned** for `{}` over {}: see `ctl status --object {}`", object->name,
                       frames, object->name);
  auto [lo, hi] = std::minmax_element(values.begin(), values.end());
  return fmt::format("**planned** `{}` {} over {}: {:.4g} → {:.4g} (range {:.4g} … {:.4g})",
                     object->name, s.head, frames, values.front(), values.back(), *lo, *hi);
}

std::optional<std::string> nowarnSection(const ast::Stmt& s, int line, int col) {
  for (size_t i = 1; i < s.values.size(); ++i) {
    const ast::Value& v = s.values[i];
    if (v.kind != ast::Value::Kind::Word || !s.values[i - 1].isWord("nowarn") ||
        !contains(v.range, line, col))
      continue;
    std::string code = v.text;
    std::replace(code.begin(), code.end(), '_', '-');
    if (auto c = diagCodeNamed(code)) return fmt::format("**{}** — {}", code, diagCodeInfo(*c).doc);
  }
  return {};
}

}  // namespace

std::optional<Hover> hoverAt(Analysis& a, const std::vector<KeywordDoc>& keywords, int line,
                             int col) {
  const ast::File* tree = a.tree();
  if (!tree) return {};
  std::vector<const ast::Stmt*> chain = statementsAt(*tree, line, col);
  if (chain.empty()) return {};
  const ast::Stmt& s = *chain.back();
  std::string context =
      chain.size() == 1 ? "top level" : blockContext(chain[chain.size() - 2]->head);
  std::vector<std::string> parts;
  SourceRange range;
  if (contains(s.headRange, line, col)) {
    range = s.headRange;
    if (const KeywordDoc* k = findKeyword(keywords, context, s.head))
      parts.push_back(keywordSection(*k));
  } else if (auto code = nowarnSection(s, line, col)) {
    parts.push_back(*code);
  } else if (const Reference* r = a.symbols.referenceAt(a.file(), line, col)) {
    range = r->range;
    if (const Symbol* sym = a.symbols.definitionOf(r->name))
      parts.push_back(definitionSection(*sym));
  }
  // Over a motion segment or a key, anywhere in its statement: what the planner made of it.
  if (context == "path of") {
    if (auto seg = segmentSection(a, s)) parts.push_back(*seg);
  } else if (auto key = keySection(a, s)) {
    parts.push_back(*key);
  }
  if (parts.empty()) return {};
  std::string md;
  for (const auto& p : parts) md += (md.empty() ? "" : "\n\n---\n\n") + p;
  return Hover{md, range};
}

}  // namespace ctl::lsp
