// Tracks and the paths along them: the track kinds, the motion segments (§3.3.1)
// with the verifier's `nowarn` codes, the mass facility and shared paths.
#include <fmt/format.h>

#include <algorithm>
#include <set>

#include "compiler/sema/forms/form.h"
#include "compiler/syntax/spelling.h"

namespace ctl::forms {
using namespace decl;
namespace {

void segmentEnd(Args& a, Segment& seg) {
  if (a.acceptWord("for")) {
    const auto* v = a.peek();
    if (v && v->kind == K::Percent) {
      auto p = a.percent("a percentage of the track");
      if (p && (*p <= 0 || *p > 100)) {
        a.fail(v->range, "a percentage of the track is more than 0% and at most 100%",
               DiagCode::OutOfRange);
        return;
      }
      if (p) seg.end = {SegmentEnd::Kind::Fraction, *p / 100.0, {}};
      return;
    }
    auto d = a.number("a distance along the track, or a percentage of it");
    if (d && *d <= 0) {
      a.fail(v->range, "a segment's length must be greater than 0", DiagCode::OutOfRange);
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
        a.fail(v->range, "a distance along the track cannot be negative", DiagCode::OutOfRange);
        return;
      }
      if (d) seg.end = {SegmentEnd::Kind::To, *d, {}};
    }
  }
}

// Every warning's code as a script writes it after `nowarn`: a word cannot hold
// '-', so scripts spell the codes with '_' (nowarn sudden_halt).
const std::vector<std::pair<std::string, DiagCode>>& warningWords() {
  static const std::vector<std::pair<std::string, DiagCode>> words = [] {
    std::vector<std::pair<std::string, DiagCode>> out;
    for (const auto& c : diagCodes())
      if (c.severity == Severity::Warning) {
        std::string w(c.code);
        std::replace(w.begin(), w.end(), '-', '_');
        out.emplace_back(w, c.id);
      }
    return out;
  }();
  return words;
}

void segmentForm(const ast::Stmt& s, Args& a, Path& path, SegmentStyle style) {
  Segment seg;
  seg.style = style;
  seg.range = s.range;
  seg.styleRange = s.headRange;
  // Durations are checked (at least 1 frame, fairings within the segment) once they are
  // frames, in resolve.
  if (a.peekNumber()) {
    seg.duration = a.duration("the segment's duration");
    if (!seg.duration) return;
  }
  segmentEnd(a, seg);
  if (style == SegmentStyle::Fair) {
    if (!a.acceptWord("in")) {
      a.fail(a.here(), "'fair' expects 'in N frames' (the in-fairing)", DiagCode::MissingValue);
      return;
    }
    seg.fairIn = a.duration("the in-fairing");
    if (!seg.fairIn) return;
    if (a.acceptWord("out")) {
      seg.fairOut = a.duration("the out-fairing");
      if (!seg.fairOut) return;
    }
    seg.method = SegmentMethod::Fairing;
  }
  if (style == SegmentStyle::Fair && a.peekWord("method")) {
    a.fail(a.peek()->range, "'fair' is sinusoidal fairing (§3.4.2); it takes no other method");
    return;
  }
  if (a.acceptWord("method")) {
    const auto* at = a.peek();
    auto m = a.oneOf({"law", "trig", "arithmetic", "fairing"}, "a method");
    if (!m) return;
    // §3.4.3, §3.4.4: one constant acceleration (or one progression of speeds)
    // cannot both speed up and slow down, so an ease is a curve: trig or fairing.
    if (style == SegmentStyle::Ease && (*m == "law" || *m == "arithmetic")) {
      a.fail(at->range,
             fmt::format("'ease' speeds up, then slows down, and one {} cannot do both: write "
                         "'method trig' or 'method fairing', or 'accelerate … method {}' then "
                         "'decelerate … method {}'",
                         *m == "law" ? "constant acceleration" : "arithmetic progression of speeds",
                         *m, *m));
      return;
    }
    seg.method = *m == "law"          ? SegmentMethod::Law
                 : *m == "trig"       ? SegmentMethod::Trig
                 : *m == "arithmetic" ? SegmentMethod::Arithmetic
                                      : SegmentMethod::Fairing;
  }
  if (a.acceptWord("nowarn")) {
    std::vector<std::string> words;
    for (const auto& [w, code] : warningWords()) words.push_back(w);
    while (a.ok() && !a.done()) {
      const auto* v = a.peek();
      auto w = a.word("a warning to silence");
      if (!w) return;
      auto it = std::find(words.begin(), words.end(), *w);
      if (it == words.end()) {
        std::string hint = closestMatch(*w, words);
        a.fail(v->range,
               fmt::format("no warning '{}'{}", *w,
                           hint.empty() ? "" : fmt::format("; did you mean '{}'?", hint)),
               DiagCode::UnknownWarning);
        return;
      }
      // Any warning the segment would give (the verifier's, §3.6.1, and the rest).
      a.diags().silence(s.range, warningWords()[it - words.begin()].second);
    }
  }
  a.finish();
  if (!a.ok()) return;
  // What each style needs (§3.3.1).
  auto need = [&](bool ok, const char* what) {
    if (!ok)
      a.fail(s.headRange, fmt::format("'{}' needs {}", s.head, what), DiagCode::MissingValue);
    return ok;
  };
  bool hasEnd = seg.end.kind != SegmentEnd::Kind::None;
  switch (style) {
    case SegmentStyle::Hold:
      if (!need(seg.duration.has_value(), "a duration: 'hold N frames'")) return;
      if (hasEnd) {
        a.fail(s.headRange, "'hold' stays where it is: it takes a duration, not a distance");
        return;
      }
      break;
    case SegmentStyle::Constant:
      if (!need(seg.duration || hasEnd, "a duration or a distance")) return;
      break;
    default:
      if (!path.mass &&
          !need(seg.duration && hasEnd, "a duration and a distance, e.g. '12 frames for 4'"))
        return;
      if (path.mass &&
          !need(seg.duration.has_value(), "a duration (the mass decides the distance)"))
        return;
  }
  path.segments.push_back(std::move(seg));
}

}  // namespace

void trackForm(const ast::Stmt& s, Args& a, FormContext& ctx) {
  TrackDef t;
  t.name = s.binding;
  t.range = s.bindingRange;
  if (t.name.empty()) {
    a.fail(
        s.headRange,
        "'track' needs a name and a kind: write 'track NAME = polyline|bspline|circle|freehand …'",
        DiagCode::MissingName);
    return;
  }
  auto kind = a.oneOf({"polyline", "bspline", "circle", "freehand"}, "a track kind");
  if (!kind) return;
  if (*kind == "circle") {
    t.kind = TrackForm::Circle;
    t.resolution = 36;
    if (!a.acceptWord("center")) {
      a.fail(a.here(), "a circle track expects 'center (x, z)'", DiagCode::MissingValue);
      return;
    }
    auto c = a.vec2("the centre");
    if (!c) return;
    t.centre = *c;
    if (!a.acceptWord("radius")) {
      a.fail(a.here(), "a circle track expects 'radius R' after its centre",
             DiagCode::MissingValue);
      return;
    }
    const auto* rv = a.peek();
    auto r = a.number("a radius");
    if (!r) return;
    if (*r <= 0) {
      a.fail(rv->range, "a circle's radius must be greater than 0", DiagCode::OutOfRange);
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
    a.finish();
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
    a.finish();
    if (!a.ok()) return;
    size_t need = t.kind == TrackForm::BSpline ? (t.closed ? 3 : 2) : 2;
    if (t.points.size() < need) {
      a.fail(
          s.values.empty() ? s.headRange : s.values[0].range,
          fmt::format("a {} track needs at least {} points, not {}", *kind, need, t.points.size()),
          DiagCode::TooFewPoints);
      return;
    }
  }
  if (!a.ok()) return;
  if (needsForms(s, ctx))
    dispatch(
        s.block.get(), fmt::format("track '{}'", t.name),
        {
            {"resolution", kOnce, "resolution N", "points computed along each span of the track",
             [&](auto&, Args& a) {
               if (auto n = a.integer("points per segment", 1, 10000)) t.resolution = *n;
               a.finish();
             }},
            {"cv", 0, "cv I (x, z)", "moves a B-spline's control vertex I (§3.2.3)",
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
                        DiagCode::OutOfRange);
                 return;
               }
               auto p = a.vec2("the control vertex's new place");
               a.finish();
               if (p) t.overrides[*i] = *p;
             }},
        },
        ctx);
  if (define(ctx, t.name, "track", t.range)) ctx.program.tracks[t.name] = std::move(t);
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
      p.lag = a.duration("the lag");
      if (!p.lag) return;
    }
    a.finish();
    if (s.block) {
      ctx.diags.error(s.block->open, "a shared path takes its motion from the leader: no block",
                      DiagCode::UnexpectedBlock);
      return;
    }
  } else {
    if (!a.acceptWord("on")) {
      a.fail(a.here(), "'path' expects 'on TRACK' or 'follows OBJECT'", DiagCode::MissingValue);
      return;
    }
    p.trackRange = a.here();
    auto t = a.word("a track name");
    if (!t) return;
    p.track = *t;
    if (a.acceptWord("from")) {
      if (!a.acceptWord("frame")) {
        a.fail(a.here(), "'from' expects 'frame N'", DiagCode::MissingValue);
        return;
      }
      p.startRange = a.here();
      auto f = a.integer("the first frame", -10000000, 10000000);
      if (!f) return;
      p.start = *f;
    }
    a.finish();
    if (!a.ok()) return;
    // The mass facility changes what segments need, so read it first.
    if (s.block)
      for (const auto& st : s.block->stmts)
        if (st.head == "mass" && !p.mass) {
          p.mass = true;
          p.massRange = st.headRange;
        }
    // A segment's usage: its style, then what it takes (§3.3.1, docs/language.md §8.10.1).
    auto seg = [&](const char* w, SegmentStyle style, const char* takes, const char* doc) {
      return Form{w, 0, fmt::format("{} {}", w, takes), doc,
                  [&p, style](const ast::Stmt& st, Args& a) { segmentForm(st, a, p, style); }};
    };
    const char* moves =
        "N frames [for D | for P% | to D | to end | to (x, z)] [method M] [nowarn WARNING…]";
    dispatch(
        s.block.get(), fmt::format("path of '{}'", p.object),
        {
            seg("accelerate", SegmentStyle::Accelerate, moves,
                "speeds up from the speed carried in (§3.3.1)"),
            seg("decelerate", SegmentStyle::Decelerate, moves, "slows down (§3.3.1)"),
            seg("constant", SegmentStyle::Constant,
                "[N frames] [for D | for P% | to D | to end | to (x, z)] [method M] "
                "[nowarn WARNING…]",
                "carries on at the current speed (§3.3.1)"),
            seg("hold", SegmentStyle::Hold, "N frames [nowarn WARNING…]",
                "stays put for the frames"),
            seg("ease", SegmentStyle::Ease, moves, "accelerates, then decelerates (§3.4.1)"),
            seg("fair", SegmentStyle::Fair,
                "N frames [for D | for P% | to D | to end | to (x, z)] in N frames [out N frames] "
                "[nowarn WARNING…]",
                "sinusoidal fairing: in-fairing, constant speed, out-fairing (§3.4.2)"),
            {"mass", kOnce, "mass [method a|b] [distance D in N frames]",
             "the mass facility: the member's mass decides the distances (§3.5)",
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
                   a.fail(v->range, "the distance must be greater than 0", DiagCode::OutOfRange);
                   return;
                 }
                 p.massDistance = *d;
                 if (!a.acceptWord("in")) {
                   a.fail(a.here(), "'mass distance D' expects 'in N frames'",
                          DiagCode::MissingValue);
                   return;
                 }
                 p.massTime = a.duration("the time it takes");
                 if (!p.massTime) return;
               }
               a.finish();
             }},
            {"double_framing", kOnce, "double_framing",
             "computes this path on alternate frames, each held twice (§5.4.4)",
             [&](auto&, Args& a) {
               p.doubleFraming = true;
               a.finish();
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
                      DiagCode::EmptyPath);
  }
  if (a.ok()) ctx.program.paths.push_back(std::move(p));
}

}  // namespace ctl::forms
