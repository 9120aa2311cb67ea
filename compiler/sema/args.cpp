#include "compiler/sema/args.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "base/utf8.h"
#include "compiler/syntax/spelling.h"

namespace ctl {
using namespace decl;

using K = ast::Value::Kind;

std::string describeValue(const ast::Value& v) {
  switch (v.kind) {
    case K::Number:
      return fmt::format("number {}", v.text);
    case K::String:
      return fmt::format("string \"{}\"", v.text);
    case K::Vector:
      return "a vector";
    case K::Range:
      return fmt::format("range {}..{}", v.text, v.secondText);
    case K::Ratio:
      return fmt::format("ratio {}:{}", v.text, v.secondText);
    case K::Percent:
      return fmt::format("{}%", v.text);
    case K::Arrow:
      return "'->'";
    case K::Word:
      return fmt::format("'{}'", v.text);
  }
  return "a value";
}

const ast::Value* Args::peek(size_t ahead) const {
  size_t i = pos_ + ahead;
  return i < stmt_.values.size() ? &stmt_.values[i] : nullptr;
}

bool Args::peekWord(const char* w, size_t ahead) const {
  if (ahead == 0) {
    if (triedAt_ != pos_) tried_.clear();
    triedAt_ = pos_;
    tried_.push_back(w);
  }
  const auto* v = peek(ahead);
  return v && v->isWord(w);
}

bool Args::peekNumber() const {
  const auto* v = peek();
  return v && v->kind == K::Number;
}

bool Args::acceptWord(const char* w) {
  if (failed_ || !peekWord(w)) return false;
  ++pos_;
  return true;
}

bool Args::acceptArrow() {
  const auto* v = peek();
  if (failed_ || !v || v->kind != K::Arrow) return false;
  ++pos_;
  return true;
}

SourceRange Args::here() const {
  if (const auto* v = peek()) return v->range;
  SourceRange r = stmt_.values.empty() ? stmt_.headRange : stmt_.values.back().range;
  if (stmt_.head == "display" && stmt_.csg && stmt_.values.empty()) r = stmt_.csg->range;
  // `track floor =`: past the '=' that follows the name.
  if (stmt_.values.empty() && !stmt_.binding.empty())
    r = stmt_.equalsRange.valid() ? stmt_.equalsRange : stmt_.bindingRange;
  // Point just past the statement's last value.
  r.col = r.endCol;
  r.endCol = r.col + 1;
  return r;
}

void Args::fail(const SourceRange& at, std::string message, DiagCode code) {
  if (failed_) return;
  failed_ = true;
  diags_.error(at, std::move(message), code);
}

bool Args::failMisspelt() {
  const auto* v = peek();
  if (failed_ || !v || v->kind != K::Word || triedAt_ != pos_) return false;
  std::string hint = closestMatch(v->text, tried_);
  if (hint.empty() || hint == v->text) return false;
  fail(v->range,
       fmt::format("unknown word '{}' in '{}'; did you mean '{}'?", v->text, stmt_.head, hint),
       DiagCode::UnknownWord);
  return true;
}

void Args::expected(const char* what) {
  if (const auto* v = peek())
    fail(v->range,
         fmt::format("'{}' expects {} here, not {}", stmt_.head, what, describeValue(*v)));
  else
    fail(here(), fmt::format("'{}' expects {}", stmt_.head, what), DiagCode::MissingValue);
}

std::optional<std::string> Args::word(const char* what) {
  if (failed_) return {};
  const auto* v = peek();
  if (!v || v->kind != K::Word) {
    expected(what);
    return {};
  }
  ++pos_;
  return v->text;
}

std::optional<std::string> Args::oneOf(const std::vector<std::string>& words, const char* what) {
  if (failed_) return {};
  const auto* v = peek();
  if (v && v->kind == K::Word)
    for (const auto& w : words)
      if (v->text == w) {
        ++pos_;
        return w;
      }
  std::string list;
  for (size_t i = 0; i < words.size(); ++i) list += (i ? ", " : "") + words[i];
  if (words.size() == 1) {  // "expects 'warn'", not "expects 'warn' (warn)"
    if (v)
      fail(v->range, fmt::format("'{}' expects '{}', not {}", stmt_.head, list, describeValue(*v)));
    else
      fail(here(), fmt::format("'{}' expects '{}'", stmt_.head, list), DiagCode::MissingValue);
    return {};
  }
  if (v)
    fail(v->range,
         fmt::format("'{}' expects {} ({}), not {}", stmt_.head, what, list, describeValue(*v)));
  else
    fail(here(), fmt::format("'{}' expects {} ({})", stmt_.head, what, list),
         DiagCode::MissingValue);
  return {};
}

std::optional<double> Args::number(const char* what) {
  if (failed_) return {};
  const auto* v = peek();
  if (!v || v->kind != K::Number) {
    expected(what);
    return {};
  }
  ++pos_;
  return v->number;
}

std::optional<double> Args::numberIn(const char* what, double lo, double hi) {
  const auto* v = peek();
  auto n = number(what);
  if (!n) return {};
  if (*n < lo || *n > hi) {
    fail(v->range, fmt::format("{} must be between {} and {}, not {}", what, lo, hi, v->text),
         DiagCode::OutOfRange);
    return {};
  }
  return n;
}

std::optional<int> Args::integer(const char* what, int lo, int hi) {
  const auto* v = peek();
  auto n = number(what);
  if (!n) return {};
  if (*n != std::floor(*n)) {
    fail(v->range, fmt::format("{} must be a whole number, not {}", what, v->text),
         DiagCode::NotInteger);
    return {};
  }
  if (*n < lo || *n > hi) {
    fail(v->range, fmt::format("{} must be between {} and {}, not {}", what, lo, hi, v->text),
         DiagCode::OutOfRange);
    return {};
  }
  return static_cast<int>(*n);
}

std::optional<double> Args::angle(const char* what) {
  if (failed_) return {};
  const auto* v = peek();
  auto n = number(what);
  if (!n) return {};
  if (acceptWord("deg")) return n;
  if (acceptWord("rad")) return *n * 180.0 / M_PI;
  // `40 degrees`, `1 radian`: the unit's name spelt out.
  static const std::vector<std::pair<const char*, const char*>> spelt = {
      {"degrees", "deg"}, {"degree", "deg"}, {"degs", "deg"},   {"radians", "rad"},
      {"radian", "rad"},  {"rads", "rad"},   {"radiant", "rad"}};
  if (const auto* u = peek(); u && u->kind == K::Word)
    for (auto [word, unit] : spelt)
      if (u->text == word) {
        fail(u->range,
             fmt::format("the unit is '{}': write {}{}, not {} {}", unit, v->text, unit, v->text,
                         u->text),
             DiagCode::UnknownUnit);
        return {};
      }
  fail(v->range, fmt::format("{} needs a unit: write {}deg", what, v->text), DiagCode::MissingUnit);
  return {};
}

std::optional<Duration> Args::duration(const char* what) {
  if (failed_) return {};
  const auto* v = peek();
  auto n = number(what);
  if (!n) return {};
  Duration d;
  d.amount = *n;
  d.range = v->range;
  if (acceptWord("frames") || acceptWord("frame") || acceptWord("f")) {
    if (*n != std::floor(*n)) {
      fail(v->range, fmt::format("a number of frames must be whole, not {}", v->text),
           DiagCode::NotInteger);
      return {};
    }
    d.unit = Duration::Unit::Frames;
  } else if (acceptWord("s") || acceptWord("seconds") || acceptWord("second")) {
    d.unit = Duration::Unit::Seconds;
  } else {
    fail(v->range, fmt::format("{} needs a unit: write {} frames or {} s", what, v->text, v->text),
         DiagCode::MissingUnit);
    return {};
  }
  return d;
}

std::optional<FrameRange> Args::frames() {
  if (failed_) return {};
  const auto* v = peek();
  if (!v) {
    expected("a frame range such as 1..25");
    return {};
  }
  auto whole = [&](double x) { return x == std::floor(x) && std::fabs(x) < 1e7; };
  if (v->kind == K::Range) {
    if (!whole(v->number) || !whole(v->second)) {
      fail(v->range, "frame numbers must be whole numbers", DiagCode::NotInteger);
      return {};
    }
    if (v->second < v->number) {
      fail(v->range, fmt::format("frame range {}..{} runs backwards", v->text, v->secondText),
           DiagCode::FrameOrder);
      return {};
    }
    ++pos_;
    return FrameRange{int(v->number), int(v->second), v->range};
  }
  if (v->kind == K::Number) {
    if (!whole(v->number)) {
      fail(v->range, "frame numbers must be whole numbers", DiagCode::NotInteger);
      return {};
    }
    // `frames 1-20` reads as the frame 1 and the number -20.
    if (const auto* next = peek(1);
        next && next->kind == K::Number && !next->text.empty() && next->text[0] == '-') {
      SourceRange both = v->range;
      both.endLine = next->range.endLine;
      both.endCol = next->range.endCol;
      fail(both,
           fmt::format("a frame range is written with '..': write {}..{}", v->text,
                       next->text.substr(1)),
           DiagCode::BadValue);
      return {};
    }
    ++pos_;
    return FrameRange{int(v->number), int(v->number), v->range};
  }
  expected("a frame range such as 1..25");
  return {};
}

std::optional<Vec3> Args::vec3(const char* what) {
  if (failed_) return {};
  const auto* v = peek();
  if (!v || v->kind != K::Vector || v->items.size() != 3) {
    if (v && v->kind == K::Vector)
      fail(v->range, fmt::format("{} has 3 components (x, y, z), not {}", what, v->items.size()),
           DiagCode::VectorSize);
    else
      expected(fmt::format("{} (x, y, z)", what).c_str());
    return {};
  }
  ++pos_;
  return Vec3{v->items[0], v->items[1], v->items[2]};
}

std::optional<Vec2> Args::vec2(const char* what) {
  if (failed_) return {};
  const auto* v = peek();
  if (!v || v->kind != K::Vector || v->items.size() != 2) {
    if (v && v->kind == K::Vector)
      fail(v->range,
           fmt::format("{} is a ground-plane point (x, z) with 2 components, not {}", what,
                       v->items.size()),
           DiagCode::VectorSize);
    else
      expected(fmt::format("{} (x, z)", what).c_str());
    return {};
  }
  ++pos_;
  return Vec2{v->items[0], v->items[1]};
}

std::optional<Rgb> Args::rgb(const char* what) {
  if (failed_) return {};
  const auto* v = peek();
  if (!v || v->kind != K::Vector || v->items.size() != 3) {
    if (v && v->kind == K::Vector)
      fail(v->range, fmt::format("{} has 3 components (r, g, b), not {}", what, v->items.size()),
           DiagCode::VectorSize);
    else
      expected(fmt::format("{} (r, g, b)", what).c_str());
    return {};
  }
  for (size_t i = 0; i < 3; ++i)
    if (v->items[i] < 0 || v->items[i] > 1) {
      fail(v->range,
           fmt::format("each component of {} must be between 0 and 1, not {}", what,
                       v->itemTexts[i]),
           DiagCode::OutOfRange);
      return {};
    }
  ++pos_;
  return Rgb{v->items[0], v->items[1], v->items[2]};
}

std::optional<Vec3> Args::scaleValue(const char* what) {
  if (failed_) return {};
  const auto* v = peek();
  if (v && v->kind == K::Number) {
    ++pos_;
    if (v->number <= 0) {
      fail(v->range, fmt::format("{} must be greater than 0", what), DiagCode::OutOfRange);
      return {};
    }
    return Vec3{v->number, v->number, v->number};
  }
  auto s = vec3(what);
  if (!s) return {};
  for (double x : *s)
    if (x <= 0) {
      fail(v->range, fmt::format("{} components must be greater than 0", what),
           DiagCode::OutOfRange);
      return {};
    }
  return s;
}

std::optional<std::string> Args::string(const char* what) {
  if (failed_) return {};
  const auto* v = peek();
  if (!v || v->kind != K::String) {
    expected(what);
    return {};
  }
  ++pos_;
  return v->text;
}

std::optional<double> Args::percent(const char* what) {
  if (failed_) return {};
  const auto* v = peek();
  if (!v || v->kind != K::Percent) {
    expected(what);
    return {};
  }
  ++pos_;
  return v->number;
}

void Args::finish() {
  if (failed_ || done()) return;
  if (failMisspelt()) return;
  const auto* v = peek();
  if (v->kind == K::Word && statementWords_ &&
      std::find(statementWords_->begin(), statementWords_->end(), v->text) !=
          statementWords_->end()) {
    fail(v->range,
         fmt::format(
             "unexpected '{}' in '{}': to start another statement, put ';' or a new line before it",
             v->text, stmt_.head),
         DiagCode::ExtraValue);
    return;
  }
  fail(v->range,
       usage_.empty() ? fmt::format("unexpected {} in '{}'", describeValue(*v), stmt_.head)
                      : fmt::format("unexpected {} in '{}' (usage: {})", describeValue(*v),
                                    stmt_.head, usage_),
       DiagCode::ExtraValue);
}

}  // namespace ctl
