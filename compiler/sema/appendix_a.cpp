#include "compiler/sema/appendix_a.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <map>
#include <memory>
#include <string_view>

#include "base/utf8.h"
#include "compiler/sema/csg_names.h"
#include "compiler/sema/forms.h"
#include "compiler/syntax/ast.h"
#include "compiler/syntax/parse.h"
#include "compiler/syntax/spelling.h"

namespace ctl {
using namespace decl;
namespace {

// The keywords as Appendix A prints them, OCR spaces removed.
const std::vector<std::string> kCamera = {"XMAX", "YMAX",         "SCREEN",
                                          "VIEW", "SCENE_CENTRE", "SCR_ROT"};
const std::vector<std::string> kFileLighting = {"BCOLOR", "FOG"};
const std::vector<std::string> kLightFields = {"LT_INTENSITY", "LT_ORIGIN", "LT_COLOR"};
const std::vector<std::string> kMaterialFields = {
    "COLOR", "SURFACE", "REFLECTION", "MIRROR", "TRANSLUCENCY", "ATTEN_RATE", "REFRACTION"};
const std::vector<std::string> kPrimitiveFields = {"NAME", "CENTER", "ROTATION", "SCALE"};

bool in(const std::vector<std::string>& words, const std::string& w) {
  return std::find(words.begin(), words.end(), w) != words.end();
}

std::string upper(std::string s) {
  for (char& c : s)
    if (c >= 'a' && c <= 'z') c = char(c - 'a' + 'A');
  return s;
}

// "; did you mean 'COLOR'?": the same word in upper case first (keywords are
// case-sensitive as printed), else the closest by spelling.
std::string hint(const std::string& word, const std::vector<std::string>& candidates) {
  std::string h = in(candidates, upper(word)) ? upper(word) : closestMatch(word, candidates);
  if (h.empty()) h = closestMatch(upper(word), candidates);
  return h.empty() ? "" : fmt::format("; did you mean '{}'?", h);
}

struct Token {
  std::string text;
  SourceRange range;
};

bool isSpace(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
}
bool isOperator(char c) {
  return c == '*' || c == '+' || c == '-' || c == '(' || c == ')';
}

// One line's words without its comment (`#` or `//` to the end of the line). In a
// DISPLAY expression (`csg`) the operators and parentheses are words of their own,
// so `head2*(head-head5)` reads as written spaced. Columns count code points.
std::vector<Token> words(const SourceFile& f, int line, bool csg) {
  std::string_view text = f.line(line);
  std::vector<Token> out;
  int col = 1;
  size_t i = 0;
  auto advance = [&] {
    i = base::utf8Next(text, i);
    ++col;
  };
  auto comment = [&] {
    return text[i] == '#' || (text[i] == '/' && i + 1 < text.size() && text[i + 1] == '/');
  };
  while (i < text.size() && !comment()) {
    if (isSpace(text[i])) {
      advance();
      continue;
    }
    Token t;
    t.range = {&f, line, col, line, col};
    size_t start = i;
    if (csg && isOperator(text[i]))
      advance();
    else
      while (i < text.size() && !isSpace(text[i]) && !comment() && !(csg && isOperator(text[i])))
        advance();
    t.text = std::string(text.substr(start, i - start));
    t.range.endCol = col;
    out.push_back(std::move(t));
  }
  return out;
}

// Numbers as the thesis prints them: `1.0`, `-8.0`, `10.`, `.95`, `256`.
std::optional<double> parseNumber(std::string_view s) {
  size_t i = 0, digits = 0;
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
  size_t body = i;
  while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i, ++digits;
  if (i < s.size() && s[i] == '.')
    for (++i; i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]));) ++i, ++digits;
  if (digits == 0) return {};
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    size_t exp = 0;
    if (++i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i, ++exp;
    if (exp == 0) return {};
  }
  if (i != s.size()) return {};
  double v = 0;
  auto [end, ec] = std::from_chars(s.data() + body, s.data() + s.size(), v);
  if (ec != std::errc() || !std::isfinite(v)) return {};
  return s[0] == '-' ? -v : v;
}

bool isName(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
  });
}

// One line: the keyword, then its values from `pos`.
struct Line {
  std::vector<Token> toks;
  size_t pos = 1;

  const Token& keyword() const { return toks[0]; }
  bool done() const { return pos >= toks.size(); }
  // Just past the last word, where a missing value goes.
  SourceRange end() const {
    SourceRange r = toks.back().range;
    r.col = r.endCol;
    r.endCol = r.col + 1;
    return r;
  }
};

enum class Block { None, Material, Primitive, Light, Display };

// A DISPLAY read, waiting for its MADE_OF and for the primitives it names.
struct Display {
  std::unique_ptr<ast::Csg> shape;  // null when the expression had an error
  SourceRange keyword, range;
  std::string material;
  SourceRange materialRange;
};

class Reader {
 public:
  Reader(const SourceFile& f, Diagnostics& d) : f_(f), d_(d) {}

  ModelFile read() {
    for (int ln = 1; ln <= f_.lineCount(); ++ln) {
      Line l{words(f_, ln, false)};
      if (l.toks.empty()) continue;
      if (l.keyword().text == "DISPLAY")
        ln = display(ln);
      else
        statement(l);
    }
    finish();
    return std::move(out_);
  }

 private:
  // ---------------------------------------------------------------- values
  void error(const SourceRange& at, std::string message, DiagCode code) {
    d_.error(at, std::move(message), code);
  }

  // Reports words left after the values: "unexpected '3' after SURFACE: SURFACE s".
  bool finishLine(const Line& l, const std::string& usage) {
    if (l.done()) return true;
    SourceRange r = SourceRange::span(l.toks[l.pos].range, l.toks.back().range);
    error(r,
          fmt::format("unexpected '{}' after {}: write {}", l.toks[l.pos].text, l.keyword().text,
                      usage),
          DiagCode::ExtraValue);
    return false;
  }

  std::optional<double> number(Line& l, const std::string& usage, const char* what = "a number") {
    if (l.done()) {
      error(l.end(), fmt::format("{} needs {}: write {}", l.keyword().text, what, usage),
            DiagCode::MissingValue);
      return {};
    }
    const Token& t = l.toks[l.pos++];
    auto v = parseNumber(t.text);
    if (!v)
      error(t.range,
            fmt::format("'{}' is not a number ({} needs {})", t.text, l.keyword().text, what),
            DiagCode::BadNumber);
    return v;
  }

  // `n` numbers and nothing after them.
  std::optional<Vec3> numbers3(Line& l, const std::string& usage) {
    Vec3 v{};
    for (int k = 0; k < 3; ++k) {
      auto x = number(l, usage, "3 numbers");
      if (!x) return {};
      v[k] = *x;
    }
    if (!finishLine(l, usage)) return {};
    return v;
  }

  std::optional<double> one(Line& l, const std::string& usage) {
    auto v = number(l, usage);
    if (!v || !finishLine(l, usage)) return {};
    return v;
  }

  bool within(const Token& t, double v, double lo, double hi, const std::string& what) {
    if (v >= lo && v <= hi) return true;
    error(t.range, fmt::format("{} must be between {} and {}, not {}", what, lo, hi, t.text),
          DiagCode::OutOfRange);
    return false;
  }

  // A number in [lo, hi], alone on its line.
  std::optional<double> oneIn(Line& l, double lo, double hi, const std::string& usage) {
    auto v = one(l, usage);
    if (v && !within(l.toks[1], *v, lo, hi, l.keyword().text)) return {};
    return v;
  }

  std::optional<int> whole(Line& l, int lo, int hi, const std::string& usage) {
    auto v = one(l, usage);
    if (!v) return {};
    if (*v != std::floor(*v)) {
      error(l.toks[1].range,
            fmt::format("{} is a whole number, not {}", l.keyword().text, l.toks[1].text),
            DiagCode::BadNumber);
      return {};
    }
    if (!within(l.toks[1], *v, lo, hi, l.keyword().text)) return {};
    return int(*v);
  }

  std::optional<Rgb> colour(Line& l, const std::string& usage) {
    auto c = numbers3(l, usage);
    if (!c) return {};
    for (int k = 0; k < 3; ++k)
      if (!within(l.toks[1 + k], (*c)[k], 0, 1, fmt::format("a {} component", l.keyword().text)))
        return {};
    return c;
  }

  // One word naming a material or primitive. `MATERIAL red metal` (the thesis'
  // spacing) is an error that says how to write it; the joined name is used.
  std::string name(Line& l, const std::string& usage) {
    if (l.done()) {
      error(l.end(), fmt::format("{} needs a name: write {}", l.keyword().text, usage),
            DiagCode::MissingValue);
      return "";
    }
    const Token& first = l.toks[l.pos];
    std::string joined = first.text;
    for (size_t i = l.pos + 1; i < l.toks.size(); ++i) joined += "_" + l.toks[i].text;
    if (l.toks.size() > l.pos + 1) {
      error(SourceRange::span(first.range, l.toks.back().range),
            fmt::format("a name is one word: write '{}'", joined), DiagCode::BadName);
    } else if (!isName(joined)) {
      error(first.range,
            fmt::format("'{}' is not a name: a name is letters, digits and '_'", joined),
            DiagCode::BadName);
    }
    l.pos = l.toks.size();
    return joined;
  }

  // ---------------------------------------------------------------- blocks
  void statement(Line& l) {
    const Token& k = l.keyword();
    const std::string& kw = k.text;
    if (kw == "MADE_OF") return madeOf(l);
    const bool known = kw == "MATERIAL" || kw == "PRIMITIVE" || kw == "LT_TYPE" ||
                       in(kCamera, kw) || in(kFileLighting, kw) || in(kMaterialFields, kw) ||
                       in(kPrimitiveFields, kw) || in(kLightFields, kw);
    if (!known) {
      error(k.range, fmt::format("unknown keyword '{}'{}", kw, hint(kw, modelFileKeywords())),
            DiagCode::UnknownKeyword);
      if (block_ == Block::Display)
        block_ = Block::None;  // its MADE_OF is likely the misspelt word
      return;
    }
    endDisplay();
    if (kw == "MATERIAL") return material(l);
    if (kw == "PRIMITIVE") return primitive(l);
    if (kw == "LT_TYPE") return light(l);
    if (in(kCamera, kw) || in(kFileLighting, kw)) {
      block_ = Block::None;
      return fileField(l);
    }
    if (in(kMaterialFields, kw)) {
      if (block_ != Block::Material) return misplaced(k, "MATERIAL", "MATERIAL name");
      if (given(k)) materialField(l, current(out_.materials, scratchMaterial_));
      return;
    }
    if (in(kPrimitiveFields, kw)) {
      if (block_ != Block::Primitive) return misplaced(k, "PRIMITIVE", "PRIMITIVE name");
      if (given(k)) primitiveField(l, current(out_.model.primitives, scratchPrimitive_));
      return;
    }
    if (block_ != Block::Light) return misplaced(k, "a light", "LT_TYPE 1 (or 0)");
    if (given(k)) lightField(l, out_.lights[index_]);
  }

  template <class T>
  T& current(std::vector<T>& v, T& scratch) {
    return index_ >= 0 ? v[index_] : scratch;
  }

  // A field given twice in one block, or a file field given twice.
  bool given(const Token& k) {
    bool file = in(kCamera, k.text) || in(kFileLighting, k.text);
    auto& seen = file ? fileGiven_ : given_;
    auto [it, fresh] = seen.emplace(k.text, k.range);
    if (fresh) return true;
    error(k.range,
          fmt::format("'{}' is given twice{}", k.text, file ? " in this file" : " in " + what_),
          DiagCode::DuplicateProperty);
    d_.note(it->second, "first given here");
    return false;
  }

  // A field outside its block: `COLOR` before any `MATERIAL`, or after a PRIMITIVE.
  void misplaced(const Token& k, const char* owner, const char* opener) {
    error(
        k.range,
        block_ == Block::None
            ? fmt::format("'{}' is a field of {}: it goes after a line '{}'", k.text, owner, opener)
            : fmt::format("'{}' is a field of {}, but it follows {}", k.text, owner, what_),
        DiagCode::Misplaced);
  }

  void open(Block b, std::string what) {
    block_ = b;
    what_ = std::move(what);
    given_.clear();
    index_ = -1;
  }

  // A name first defined in this file, else an error with a note at the first.
  bool fresh(std::map<std::string, SourceRange>& names, const std::string& name,
             const SourceRange& at, const char* kind) {
    if (name.empty()) return false;
    auto [it, isNew] = names.emplace(name, at);
    if (isNew) return true;
    error(at, fmt::format("{} '{}' is already defined in this file", kind, name),
          DiagCode::DuplicateName);
    d_.note(it->second, "first defined here");
    return false;
  }

  void material(Line& l) {
    SourceRange at = l.done() ? l.keyword().range : l.toks[1].range;
    std::string n = name(l, "MATERIAL name");
    open(Block::Material, fmt::format("MATERIAL '{}'", n));
    scratchMaterial_ = Material{};
    if (!fresh(materialNames_, n, at, "MATERIAL")) return;
    Material m;
    m.name = n;
    m.range = at;
    out_.materials.push_back(m);
    index_ = int(out_.materials.size()) - 1;
  }

  void materialField(Line& l, Material& m) {
    const std::string& kw = l.keyword().text;
    auto unit = [&](double& field) {
      if (auto v = oneIn(l, 0, 1, kw + " 0..1")) field = *v;
    };
    if (kw == "COLOR") {
      if (auto c = colour(l, "COLOR r g b")) m.colour = *c;
    } else if (kw == "SURFACE") {
      unit(m.surface);
    } else if (kw == "REFLECTION") {
      unit(m.reflection);
    } else if (kw == "MIRROR") {
      unit(m.mirror);
    } else if (kw == "TRANSLUCENCY") {
      unit(m.translucency);
    } else if (kw == "ATTEN_RATE") {
      if (auto v = oneIn(l, 0, 1000, "ATTEN_RATE rate")) m.attenRate = *v;
    } else if (auto v = oneIn(l, 1, 5, "REFRACTION index")) {
      m.refraction = *v;
    }
  }

  void primitive(Line& l) {
    SourceRange at = l.done() ? l.keyword().range : l.toks[1].range;
    std::string n = name(l, "PRIMITIVE name");
    open(Block::Primitive, fmt::format("PRIMITIVE '{}'", n));
    scratchPrimitive_ = Primitive{};
    if (!fresh(primitiveNames_, n, at, "PRIMITIVE")) return;
    Primitive p;
    p.name = n;
    p.range = at;
    out_.model.primitives.push_back(p);
    typed_.push_back(false);
    index_ = int(out_.model.primitives.size()) - 1;
  }

  void primitiveField(Line& l, Primitive& p) {
    const std::string& kw = l.keyword().text;
    if (kw == "NAME") {
      std::vector<std::string> types;
      for (const auto& [k, w] : table::kShapeNames) types.push_back(upper(std::string(w)));
      std::string usage = "NAME SPHERE (or CONE, CUBE, CYLINDER, ELLIPSOID, PLANE, TORUS)";
      if (l.done()) {
        error(l.end(), fmt::format("NAME needs the primitive's type: write {}", usage),
              DiagCode::MissingValue);
        return;
      }
      const Token& t = l.toks[l.pos++];
      if (!finishLine(l, usage)) return;
      for (const auto& [k, w] : table::kShapeNames)  // the table's words, in capitals
        if (t.text == upper(std::string(w))) {
          p.shape = k;
          if (index_ >= 0) typed_[index_] = true;
          return;
        }
      if (index_ >= 0) typed_[index_] = true;  // reported here, not again as missing
      std::string h = hint(t.text, types);
      error(t.range,
            fmt::format(
                "unknown primitive type '{}'{}", t.text,
                h.empty() ? ": the types are CONE, CUBE, CYLINDER, ELLIPSOID, PLANE, SPHERE, TORUS"
                          : h),
            DiagCode::UnknownType);
    } else if (kw == "CENTER") {
      if (auto v = numbers3(l, "CENTER x y z")) p.centre = *v;
    } else if (kw == "ROTATION") {
      rotation(l, p);
    } else {
      scale(l, p);
    }
  }

  // `ROTATION 0x 0y 0z`: degrees, each with its axis; an axis left out is 0.
  void rotation(Line& l, Primitive& p) {
    const std::string usage = "ROTATION 0x 0y 0z";
    if (l.done()) {
      error(l.end(), fmt::format("ROTATION needs angles with their axes: write {}", usage),
            DiagCode::MissingValue);
      return;
    }
    std::map<char, SourceRange> seen;
    Vec3 r{0, 0, 0};
    while (!l.done()) {
      const Token& t = l.toks[l.pos++];
      char axis = t.text.empty() ? 0 : t.text.back();
      std::string digits = t.text.substr(0, t.text.size() - 1);
      if (axis != 'x' && axis != 'y' && axis != 'z') {
        error(t.range, fmt::format("'{}' is not an angle with its axis: write {}", t.text, usage),
              DiagCode::BadValue);
        return;
      }
      auto v = parseNumber(digits);
      if (!v) {
        bool letterO = !digits.empty() && (digits[0] == 'O' || digits[0] == 'o') &&
                       parseNumber("0" + digits.substr(1));
        error(t.range,
              letterO ? fmt::format("'{}' is not an angle: the letter O for a zero? write '0{}'",
                                    t.text, t.text.substr(1))
                      : fmt::format("'{}' is not an angle with its axis: write {}", t.text, usage),
              DiagCode::BadNumber);
        return;
      }
      auto [it, isNew] = seen.emplace(axis, t.range);
      if (!isNew) {
        error(t.range, fmt::format("the {} angle is given twice in ROTATION", axis),
              DiagCode::DuplicateProperty);
        d_.note(it->second, "first given here");
        return;
      }
      r[axis - 'x'] = *v;
    }
    p.rotation = r;
  }

  // `SCALE s` or `SCALE sx sy sz`, each > 0.
  void scale(Line& l, Primitive& p) {
    const std::string usage = "SCALE s  or  SCALE sx sy sz";
    std::vector<double> v;
    while (!l.done() && v.size() < 3) {
      auto x = number(l, usage);
      if (!x) return;
      if (*x <= 0) {
        error(l.toks[l.pos - 1].range,
              fmt::format("a SCALE must be more than 0, not {}", l.toks[l.pos - 1].text),
              DiagCode::OutOfRange);
        return;
      }
      v.push_back(*x);
    }
    if (v.empty()) {
      error(l.end(), fmt::format("SCALE needs one number or three: write {}", usage),
            DiagCode::MissingValue);
      return;
    }
    if (!finishLine(l, usage)) return;
    if (v.size() == 2) {
      error(l.end(), fmt::format("SCALE needs one number or three, not two: write {}", usage),
            DiagCode::MissingValue);
      return;
    }
    p.scale = v.size() == 1 ? Vec3{v[0], v[0], v[0]} : Vec3{v[0], v[1], v[2]};
  }

  // `LT_TYPE 1` (point) or `LT_TYPE 0` (infinite) starts a light.
  void light(Line& l) {
    if (!out_.lightingAt.valid()) out_.lightingAt = l.keyword().range;
    open(Block::Light, "a light (LT_TYPE)");
    Object o;
    o.kind = ObjectKind::Light;
    o.name = fmt::format("light{}", out_.lights.size() + 1);
    o.range = l.keyword().range;
    const std::string usage = "LT_TYPE 1 (a point light) or LT_TYPE 0 (an infinite light)";
    if (auto t = one(l, usage)) {
      if (*t == 1 || *t == 0)
        o.lightType = *t == 1 ? LightType::Point : LightType::Infinite;
      else
        error(l.toks[1].range,
              fmt::format("LT_TYPE is 1 (a point light) or 0 (an infinite light), not {}",
                          l.toks[1].text),
              DiagCode::OutOfRange);
    }
    out_.lights.push_back(o);
    originAt_.push_back({});
    index_ = int(out_.lights.size()) - 1;
  }

  void lightField(Line& l, Object& o) {
    const std::string& kw = l.keyword().text;
    if (kw == "LT_INTENSITY") {
      if (auto v = oneIn(l, 0, 1, "LT_INTENSITY 0..1")) o.intensity = *v;
      o.declared[Param::Intensity] = l.keyword().range;
    } else if (kw == "LT_ORIGIN") {
      if (auto v = numbers3(l, "LT_ORIGIN x y z")) o.position = *v;
      originAt_[index_] = SourceRange::span(l.keyword().range, l.toks.back().range);
      o.declared[Param::Position] = o.declared[Param::Height] = l.keyword().range;
    } else if (auto c = colour(l, "LT_COLOR r g b")) {
      o.colour = *c;
    }
  }

  void fileField(Line& l) {
    const Token& k = l.keyword();
    const std::string& kw = k.text;
    bool camera = in(kCamera, kw);
    SourceRange& first = camera ? out_.cameraAt : out_.lightingAt;
    if (!first.valid()) first = k.range;
    if (!given(k)) return;
    AppendixCamera& c = out_.camera;
    if (kw == "XMAX") {
      if (auto v = whole(l, 1, 65536, "XMAX pixels")) c.xmax = *v;
    } else if (kw == "YMAX") {
      if (auto v = whole(l, 1, 65536, "YMAX pixels")) c.ymax = *v;
    } else if (kw == "SCREEN") {
      if (auto v = numbers3(l, "SCREEN w h d")) c.screen = *v;
    } else if (kw == "VIEW") {
      if (auto v = numbers3(l, "VIEW x y z")) c.view = *v;
    } else if (kw == "SCENE_CENTRE") {
      if (auto v = numbers3(l, "SCENE_CENTRE x y z")) c.sceneCentre = *v;
    } else if (kw == "SCR_ROT") {
      if (auto v = one(l, "SCR_ROT angle")) c.screenRotation = *v;
    } else if (kw == "BCOLOR") {
      if (auto v = colour(l, "BCOLOR r g b")) out_.background = *v;
    } else if (auto v = oneIn(l, 0, 10, "FOG density")) {
      out_.fog = *v;
    }
  }

  // ---------------------------------------------------------------- displays
  // `DISPLAY expr`, continued on the next lines while it ends with an operator or
  // has a '(' open; `MADE_OF` may follow on the same line. Returns the last line read.
  int display(int ln) {
    endDisplay();
    std::vector<Token> toks = words(f_, ln, true);
    Token keyword = toks.front();
    toks.erase(toks.begin());
    auto unfinished = [&] {
      int depth = 0;
      for (const auto& t : toks) depth += t.text == "(" ? 1 : t.text == ")" ? -1 : 0;
      return depth > 0 ||
             (!toks.empty() && isOperator(toks.back().text[0]) && toks.back().text != ")");
    };
    auto madeOfIn = [&] {
      return std::find_if(toks.begin(), toks.end(),
                          [](const Token& t) { return t.text == "MADE_OF"; });
    };
    while (unfinished() && madeOfIn() == toks.end()) {
      int next = ln + 1;
      while (next <= f_.lineCount() && words(f_, next, false).empty()) ++next;
      if (next > f_.lineCount()) break;
      std::vector<Token> more = words(f_, next, true);
      if (in(modelFileKeywords(), more.front().text)) break;
      toks.insert(toks.end(), more.begin(), more.end());
      ln = next;
    }
    Line madeOfLine;
    if (auto it = madeOfIn(); it != toks.end()) {
      madeOfLine.toks.assign(it, toks.end());
      toks.erase(it, toks.end());
    }
    startDisplay(keyword, toks);
    if (!madeOfLine.toks.empty()) madeOf(madeOfLine);
    return ln;
  }

  void startDisplay(const Token& keyword, const std::vector<Token>& toks) {
    open(Block::Display, "a DISPLAY");
    pending_ = Display{};
    pending_.keyword = keyword.range;
    pending_.range =
        toks.empty() ? keyword.range : SourceRange::span(keyword.range, toks.back().range);
    if (toks.empty()) {
      SourceRange r = keyword.range;
      r.col = r.endCol;
      r.endCol = r.col + 1;
      error(r, "DISPLAY needs an expression over the primitives: write DISPLAY a * (b - c) + d",
            DiagCode::MissingValue);
      return;
    }
    // The scripts' parser reads the expression (grammar/Ctl.g4, rule csgExpression),
    // with their limits: nesting of '(' and the number of terms.
    std::vector<CsgWord> words;
    words.reserve(toks.size());
    for (const Token& t : toks) words.push_back({t.text, t.range});
    pending_.shape = parseCsgExpression(words, "the DISPLAY expression", d_);
  }

  void madeOf(Line& l) {
    if (block_ != Block::Display) {
      error(l.keyword().range, "MADE_OF follows a DISPLAY expression", DiagCode::Misplaced);
      return;
    }
    SourceRange at = l.done() ? l.end() : l.toks[l.pos].range;
    pending_.material = name(l, "MADE_OF material");
    pending_.materialRange = at;
    block_ = Block::None;
    if (pending_.shape && !pending_.material.empty()) displays_.push_back(std::move(pending_));
  }

  // A DISPLAY followed by something other than its MADE_OF.
  void endDisplay() {
    if (block_ != Block::Display) return;
    block_ = Block::None;
    if (pending_.shape)
      error(pending_.keyword,
            "this DISPLAY has no MADE_OF: write 'MADE_OF material' after its expression",
            DiagCode::MissingValue);
  }

  // The expression into the tree, operands first; the node's index.
  int resolve(const ast::Csg& c, CsgTree& tree, bool& ok) {
    if (c.op == ast::Csg::Op::Leaf) {
      auto it = primitiveIndex_.find(c.name);
      if (it == primitiveIndex_.end()) {
        std::vector<std::string> names;
        for (const auto& p : out_.model.primitives) names.push_back(p.name);
        std::string h = closestMatch(c.name, names);
        error(c.range,
              fmt::format("unknown primitive '{}' in DISPLAY{}", c.name,
                          h.empty() ? "" : fmt::format("; did you mean '{}'?", h)),
              DiagCode::UnknownName);
        ok = false;
        return csgLeaf(tree, -1);
      }
      return csgLeaf(tree, it->second);
    }
    const int left = resolve(*c.left, tree, ok);
    const int right = resolve(*c.right, tree, ok);
    return csgCombine(tree, csgOpOf(c.op), left, right);
  }

  // ---------------------------------------------------------------- the whole file
  void finish() {
    endDisplay();
    for (size_t i = 0; i < out_.model.primitives.size(); ++i) {
      const Primitive& p = out_.model.primitives[i];
      primitiveIndex_.emplace(p.name, int(i));
      if (!typed_[i])
        error(p.range,
              fmt::format("PRIMITIVE '{}' has no type: add a line 'NAME SPHERE' (or CUBE, …)",
                          p.name),
              DiagCode::MissingValue);
    }
    for (size_t i = 0; i < out_.lights.size(); ++i) {
      Object& o = out_.lights[i];
      if (!originAt_[i].valid()) {
        error(o.range, "this light has no LT_ORIGIN: add a line 'LT_ORIGIN x y z'",
              DiagCode::MissingValue);
        continue;
      }
      // An infinite light shines from the direction of its origin towards the world's.
      if (o.lightType == LightType::Infinite) {
        const Vec3& p = o.position;
        double len = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
        if (len < 1e-12)
          error(originAt_[i],
                "an infinite light shines from its LT_ORIGIN towards 0 0 0, so it cannot be 0 0 0",
                DiagCode::OutOfRange);
        else
          o.direction = {-p[0] / len, -p[1] / len, -p[2] / len};
      }
    }
    std::vector<std::string> materials;
    for (const auto& m : out_.materials) materials.push_back(m.name);
    for (auto& d : displays_) {
      bool ok = true;
      CsgTree shape;
      resolve(*d.shape, shape, ok);
      if (!materialNames_.count(d.material)) {
        std::string h = closestMatch(d.material, materials);
        error(d.materialRange,
              fmt::format("unknown material '{}' in MADE_OF{}", d.material,
                          h.empty() ? "" : fmt::format("; did you mean '{}'?", h)),
              DiagCode::UnknownName);
        ok = false;
      }
      if (!ok) continue;
      ModelPart part;
      part.shape = std::move(shape);
      part.material = d.material;
      part.range = d.range;
      part.materialRange = d.materialRange;
      out_.model.parts.push_back(std::move(part));
    }
  }

  const SourceFile& f_;
  Diagnostics& d_;
  ModelFile out_;
  Block block_ = Block::None;
  std::string what_;  // the block being read, for messages: "MATERIAL 'cornea'"
  int index_ = -1;    // the block's entry in out_; -1: a scratch one (duplicate or unnamed)
  Material scratchMaterial_;
  Primitive scratchPrimitive_;
  std::map<std::string, SourceRange> given_, fileGiven_;  // fields given so far
  std::map<std::string, SourceRange> materialNames_, primitiveNames_;
  std::map<std::string, int> primitiveIndex_;
  std::vector<bool> typed_;            // per primitive: it has its NAME line
  std::vector<SourceRange> originAt_;  // per light: its LT_ORIGIN line
  Display pending_;                    // the DISPLAY waiting for its MADE_OF
  std::vector<Display> displays_;
};

}  // namespace

const std::vector<std::string>& modelFileKeywords() {
  static const std::vector<std::string> all = [] {
    std::vector<std::string> w = kCamera;
    w.insert(w.end(), kFileLighting.begin(), kFileLighting.end());
    w.push_back("LT_TYPE");
    w.insert(w.end(), kLightFields.begin(), kLightFields.end());
    w.push_back("MATERIAL");
    w.insert(w.end(), kMaterialFields.begin(), kMaterialFields.end());
    w.push_back("PRIMITIVE");
    w.insert(w.end(), kPrimitiveFields.begin(), kPrimitiveFields.end());
    w.push_back("DISPLAY");
    w.push_back("MADE_OF");
    return w;
  }();
  return all;
}

bool looksLikeModelFile(const SourceFile& file) {
  if (file.text.find('\0') != std::string::npos) return false;
  for (int ln = 1; ln <= file.lineCount(); ++ln) {
    const std::vector<Token> toks = words(file, ln, false);
    if (toks.empty()) continue;
    // A misspelt keyword still counts (its error says "did you mean"); a word like
    // "root:x:0:0:root:/root:/bin/bash" does not.
    return !hint(toks[0].text, modelFileKeywords()).empty();
  }
  return true;  // blank or comments only: nothing to show
}

ModelFile readModelFile(const SourceFile& file, Diagnostics& diags) {
  // Found by fuzz_model: a keyword with a stray byte was echoed into the message, which
  // must stay UTF-8 (JSON diagnostics). As for scripts: one error at the first bad byte.
  int line = 1, col = 1;
  for (size_t i = 0; i < file.text.size();) {
    const size_t len = base::utf8SequenceLength(file.text, i);
    if (len == 0) {
      diags.error(SourceRange{&file, line, col, line, col + 1},
                  fmt::format("invalid UTF-8 (byte 0x{:02x}); model files must be UTF-8 text",
                              static_cast<unsigned char>(file.text[i])),
                  DiagCode::InvalidUtf8);
      return {};
    }
    if (file.text[i] == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
    i += len;
  }
  return Reader(file, diags).read();
}

}  // namespace ctl
