#include "table/table.h"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string_view>
#include <unordered_map>

#include "base/integer.h"
#include "table/limits.h"

namespace ctl::table {

static const char* kColumns =
    "columns frame object x y z heading tilt zoom screen intensity pose scale squash squash_axis "
    "rotation "
    "rotation_axis visible colours";
static constexpr size_t kColumnCount = 18;

std::string formatNumber(double v) {
  if (!std::isfinite(v)) v = 0;
  std::string s = fmt::format("{:.6f}", v);
  if (s == "-0.000000") s = "0.000000";
  return s;
}

double canonical(double v) {
  if (!std::isfinite(v)) return 0;
  // Fast and exact away from a half: n is then the 6-decimal rounding of v whatever the
  // product's rounding error (< 2^-53 · 1e12 here), and n / 1e6, both exact, divides to
  // the double nearest n·10⁻⁶, which is what strtod makes of formatNumber's digits.
  const double scaled = v * 1e6;
  if (std::fabs(scaled) < 1e12) {
    const double n = std::nearbyint(scaled);
    if (std::fabs(scaled - n) < 0.499) {
      const double r = n / 1e6;
      return r == 0 ? 0.0 : r;
    }
  }
  const double r = std::strtod(formatNumber(v).c_str(), nullptr);
  return r == 0 ? 0.0 : r;
}

static void canonicalise(Vec3& v) {
  for (double& x : v) x = canonical(x);
}

void canonicalise(Table& t) {
  auto num = [](double& x) { x = canonical(x); };
  auto word = [](std::string& w) {
    if (w.empty()) w = "-";
  };
  num(t.fps);
  word(t.set);
  for (auto& o : t.objects) word(o.model);
  Models& m = t.models;
  for (auto& mat : m.materials) {
    canonicalise(mat.colour);
    for (double* x : {&mat.surface, &mat.reflection, &mat.mirror, &mat.translucency, &mat.attenRate,
                      &mat.refraction})
      num(*x);
  }
  for (auto& model : m.models)
    for (auto& p : model.primitives) {
      canonicalise(p.centre);
      canonicalise(p.rotation);
      canonicalise(p.scale);
      num(p.tube);
    }
  Stage& st = m.stage;
  num(st.ground);
  num(st.viewerHeight);
  canonicalise(st.background);
  num(st.fog);
  for (auto& p : st.models) canonicalise(p.at);
  canonicalise(st.ambient);
  for (auto& l : m.lights) {
    canonicalise(l.colour);
    // A light aimed by heading has no direction in the table: a reader takes the default.
    if (l.aimByHeading) l.direction = LightInfo{}.direction;
    canonicalise(l.direction);
    num(l.spotAngle);
  }
  for (auto& c : m.cast) canonicalise(c.pivot);
  for (auto& r : t.rows) {
    canonicalise(r.position);
    for (double* x :
         {&r.heading, &r.tilt, &r.zoom, &r.screen, &r.intensity, &r.scale, &r.squash, &r.rotation})
      num(*x);
    word(r.pose);
    canonicalise(r.squashAxis);
    canonicalise(r.rotationAxis);
    for (auto& c : r.colours) canonicalise(c.rgb);
  }
}

// The one number format, appended: fixed, 6 decimals, never "-0.000000".
// A number of any size: 1e308 has 309 digits before its point, all of them written.
static void appendNumber(fmt::memory_buffer& buf, double v) {
  if (!std::isfinite(v)) v = 0;
  const size_t start = buf.size();
  fmt::format_to(std::back_inserter(buf), "{:.6f}", v);
  if (buf.size() - start == 9 && std::string_view(buf.data() + start, 9) == "-0.000000") {
    buf.resize(start);
    buf.append(std::string_view("0.000000"));
  }
}

std::string formatVec(const Vec3& v) {
  return fmt::format("{},{},{}", formatNumber(v[0]), formatNumber(v[1]), formatNumber(v[2]));
}

static std::string quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out + "\"";
}

// A display's expression in prefix order from `node`: operators + * -, primitives by name.
static void writeShape(std::string& out, const Model& m, const CsgTree& tree, int node,
                       int depth = 0) {
  out += ' ';
  if (node < 0 || node >= int(tree.nodes.size()) || depth > 10000) {
    out += '?';
    return;
  }
  const CsgNode& n = tree.nodes[size_t(node)];
  if (n.op == CsgOp::Leaf) {
    out += n.primitive >= 0 && n.primitive < int(m.primitives.size())
               ? m.primitives[size_t(n.primitive)].name
               : std::string("?");
    return;
  }
  out += csgSymbol(n.op);
  writeShape(out, m, tree, n.left, depth + 1);
  writeShape(out, m, tree, n.right, depth + 1);
}

// An object's name from its code (lights, cast members and rows refer to objects by
// name in the text, by code in memory); "?" for a code no object has.
static std::string_view nameOf(const Table& t, int code) {
  return code >= 1 && code <= int(t.objects.size())
             ? std::string_view(t.objects[size_t(code - 1)].name)
             : std::string_view("?");
}

std::string writeModels(const Table& t) {
  const Models& m = t.models;
  std::string out;
  const RenderInfo& r = m.render;
  out += fmt::format("render {} {} {} {}\n", r.renderer, r.samples, r.maxDepth, quote(r.output));
  for (const auto& mat : m.materials)
    out +=
        fmt::format("material {} {} {} {} {} {} {} {} {}\n", mat.name, formatVec(mat.colour),
                    formatNumber(mat.surface), formatNumber(mat.reflection),
                    formatNumber(mat.mirror), formatNumber(mat.translucency),
                    formatNumber(mat.attenRate), formatNumber(mat.refraction), quote(mat.texture));
  for (const auto& model : m.models) {
    out += fmt::format("model {}\n", model.name);
    for (const auto& p : model.primitives)
      out += fmt::format("primitive {} {} {} {} {} {}\n", p.name, shapeName(p.shape),
                         formatVec(p.centre), formatVec(p.rotation), formatVec(p.scale),
                         formatNumber(p.tube));
    for (const auto& d : model.displays) {
      out += fmt::format("display {}", d.material);
      writeShape(out, model, d.shape, d.shape.root);
      out += '\n';
    }
  }
  const Stage& st = m.stage;
  out += fmt::format("ground {}\n", formatNumber(st.ground));
  out += fmt::format("plan {} {}\n", st.parallelPlan ? "parallel" : "perspective",
                     formatNumber(st.viewerHeight));
  out += fmt::format("background {}\n", formatVec(st.background));
  out += fmt::format("ambient {}\n", formatVec(st.ambient));
  out += fmt::format("fog {}\n", formatNumber(st.fog));
  for (const auto& p : st.models) out += fmt::format("place {} {}\n", p.model, formatVec(p.at));
  for (const auto& l : m.lights)
    out += fmt::format("light {} {} {} {} {}\n", nameOf(t, l.object), lightTypeName(l.type),
                       formatVec(l.colour),
                       l.aimByHeading ? std::string("heading") : formatVec(l.direction),
                       formatNumber(l.spotAngle));
  for (const auto& c : m.cast) {
    out += fmt::format("cast {} {} ", nameOf(t, c.object), formatVec(c.pivot));
    if (c.scheme.empty()) out += '-';
    for (size_t i = 0; i < c.scheme.size(); ++i)
      out += fmt::format("{}{}={}", i ? ";" : "", c.scheme[i].from, c.scheme[i].to);
    out += '\n';
  }
  return out;
}

// One row and its newline, appended.
static void appendRow(fmt::memory_buffer& buf, const Table& t, const Row& r) {
  auto num = [&buf](double v) { appendNumber(buf, v); };
  auto vec = [&](const Vec3& v) {
    num(v[0]);
    buf.push_back(',');
    num(v[1]);
    buf.push_back(',');
    num(v[2]);
  };
  auto sp = [&buf] { buf.push_back(' '); };
  fmt::format_to(std::back_inserter(buf), "{} {} ", r.frame, nameOf(t, r.object));
  for (double v : {r.position[0], r.position[1], r.position[2], r.heading, r.tilt, r.zoom, r.screen,
                   r.intensity}) {
    num(v);
    sp();
  }
  const std::string& pose = r.pose.empty() ? std::string("-") : r.pose;
  buf.append(pose.data(), pose.data() + pose.size());
  sp();
  num(r.scale);
  sp();
  num(r.squash);
  sp();
  vec(r.squashAxis);
  sp();
  num(r.rotation);
  sp();
  vec(r.rotationAxis);
  sp();
  buf.push_back(r.visible ? '1' : '0');
  sp();
  if (r.colours.empty()) buf.push_back('-');
  for (size_t i = 0; i < r.colours.size(); ++i) {
    const auto& c = r.colours[i];
    if (i) buf.push_back(';');
    buf.append(c.material.data(), c.material.data() + c.material.size());
    buf.push_back('=');
    num(c.rgb[0]);
    buf.push_back(',');
    num(c.rgb[1]);
    buf.push_back(',');
    num(c.rgb[2]);
  }
  buf.push_back('\n');
}

std::string writeRow(const Table& t, const Row& r) {
  fmt::memory_buffer buf;
  appendRow(buf, t, r);
  return std::string(buf.data(), buf.size());
}

std::string write(const Table& t) {
  std::string out;
  out += fmt::format("ctl-table {}\n", kVersion);
  out += fmt::format("scene {} {}\n", t.sceneNumber, quote(t.title));
  out += fmt::format("set {}\n", t.set.empty() ? "-" : t.set);
  out += fmt::format("frames {} {}\n", t.firstFrame, t.lastFrame);
  out += fmt::format("fps {}\n", formatNumber(t.fps));
  out += fmt::format("field {}:{}\n", t.fieldH, t.fieldW);
  out += fmt::format("width {}\n", t.width);
  for (const auto& o : t.objects)
    out +=
        fmt::format("object {} {} {}\n", o.name, kindName(o.kind), o.model.empty() ? "-" : o.model);
  for (const auto& s : t.shots) out += fmt::format("shot {} {} {}\n", s.camera, s.first, s.last);
  out += writeModels(t);
  out += kColumns;
  out += '\n';
  // Rows straight into one buffer: a 100 MB table is built without a string per number.
  fmt::memory_buffer buf;
  buf.reserve(t.rows.size() * 160);
  for (const auto& r : t.rows) appendRow(buf, t, r);
  out.append(buf.data(), buf.size());
  return out;
}

namespace {

struct Reader {
  std::string_view text;
  size_t pos = 0;
  int lineNo = 0;
  ReadError& err;
  std::string line;
  std::unordered_map<std::string, int> codes;  // object name → code (its object line's place)

  bool next() {
    if (pos >= text.size()) return false;
    size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    line.assign(text.substr(pos, end - pos));
    pos = end + 1;
    ++lineNo;
    return true;
  }
  bool fail(std::string msg) {
    err.line = lineNo;
    err.message = std::move(msg);
    return false;
  }
};

using base::parseInt;

bool parseDouble(const std::string& s, double& out) {
  if (s.empty()) return false;
  errno = 0;
  char* end = nullptr;
  out = std::strtod(s.c_str(), &end);
  if (*end || errno || !std::isfinite(out)) return false;
  out = canonical(out);  // a hand-written "0.1234567" holds what it writes back as
  return true;
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s) {
    if (c == sep) {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

bool parseVec(const std::string& s, Vec3& out) {
  auto parts = split(s, ',');
  return parts.size() == 3 && parseDouble(parts[0], out[0]) && parseDouble(parts[1], out[1]) &&
         parseDouble(parts[2], out[2]);
}

std::vector<std::string> words(const std::string& s) {
  std::vector<std::string> out;
  size_t i = 0, n = s.size();
  while (i < n) {
    while (i < n && (s[i] == ' ' || s[i] == '\t' || s[i] == '\r')) ++i;
    size_t j = i;
    while (j < n && s[j] != ' ' && s[j] != '\t' && s[j] != '\r') ++j;
    if (j > i) out.emplace_back(s, i, j - i);
    i = j;
  }
  return out;
}

// Words of a line, where a word opening with '"' runs to its closing quote and is
// unescaped (\" \\ \n); `quoted` tells such words apart. False on an unclosed quote.
bool quotedWords(const std::string& s, std::vector<std::string>& out, std::vector<bool>& quoted) {
  size_t i = 0, n = s.size();
  while (i < n) {
    while (i < n && (s[i] == ' ' || s[i] == '\t' || s[i] == '\r')) ++i;
    if (i >= n) break;
    if (s[i] == '"') {
      std::string w;
      size_t j = i + 1;
      for (; j < n && s[j] != '"'; ++j) {
        if (s[j] == '\\' && j + 1 < n) {
          ++j;
          w += s[j] == 'n' ? '\n' : s[j];
        } else {
          w += s[j];
        }
      }
      if (j >= n) return false;
      out.push_back(std::move(w));
      quoted.push_back(true);
      i = j + 1;
      continue;
    }
    size_t j = i;
    while (j < n && s[j] != ' ' && s[j] != '\t' && s[j] != '\r') ++j;
    out.emplace_back(s, i, j - i);
    quoted.push_back(false);
    i = j;
  }
  return true;
}

// One complete prefix expression from f[i…] into the tree, operands first (as the
// compiler builds it); the node's index, or -1 when malformed.
// `depth` operators are open above f[i]; deeper than kMaxCsgDepth, more than
// kMaxCsgLeaves names, or a name that is not one of the model's primitives, sets `why`
// and gives -1.
int parseShape(const std::vector<std::string>& f, size_t& i, const Model& m, CsgTree& out,
               std::string& why, int depth = 0) {
  if (i >= f.size()) {
    why = "a display's expression is malformed (prefix: + * - and primitive names)";
    return -1;
  }
  const std::string& w = f[i++];
  if (auto op = csgOpNamed(w)) {
    if (depth >= kMaxCsgDepth) {
      why =
          fmt::format("a display's shape is more than {} operators deep (the limit)", kMaxCsgDepth);
      return -1;
    }
    const int left = parseShape(f, i, m, out, why, depth + 1);
    if (left < 0) return -1;
    const int right = parseShape(f, i, m, out, why, depth + 1);
    if (right < 0) return -1;
    return csgCombine(out, *op, left, right);
  }
  // Every node is a name or an operator before it: at most depth + 1 of them open.
  if (out.nodes.size() >= 2 * size_t(kMaxCsgLeaves)) {
    why = fmt::format("a display's shape names more than {} primitives (the limit)", kMaxCsgLeaves);
    return -1;
  }
  for (size_t p = 0; p < m.primitives.size(); ++p)
    if (m.primitives[p].name == w) return csgLeaf(out, int(p));
  why = fmt::format("a display names '{}', which is not a primitive of model '{}'", w, m.name);
  return -1;
}

// One line of the models section into t.models; names it refers to must come before it.
bool readModelLine(Reader& r, Table& t) {
  std::vector<std::string> f;
  std::vector<bool> q;
  if (!quotedWords(r.line, f, q)) return r.fail("a quoted string is not closed");
  Models& m = t.models;
  const std::string& key = f[0];
  auto findModel = [&](const std::string& name) {
    return std::any_of(m.models.begin(), m.models.end(),
                       [&](const Model& x) { return x.name == name; });
  };
  // A light or cast line names its object: one declared above, of that kind.
  auto object = [&](const std::string& w, ObjectKind kind, int& code) {
    auto it = r.codes.find(w);
    if (it == r.codes.end()) return false;
    code = it->second;
    return t.objects[size_t(code - 1)].kind == kind;
  };
  if (key == "render") {
    RenderInfo& ri = m.render;
    if (f.size() != 5 || !(f[1] == "ray" || f[1] == "wire") || !parseInt(f[2], ri.samples) ||
        !parseInt(f[3], ri.maxDepth) || !q[4])
      return r.fail("expected 'render ray|wire SAMPLES MAX_DEPTH \"OUTPUT\"'");
    if (ri.samples < 1 || ri.samples > kMaxSamples)
      return r.fail(
          fmt::format("samples per pixel {} is not from 1 to {}", ri.samples, kMaxSamples));
    if (ri.maxDepth < kMinDepth || ri.maxDepth > kMaxDepth)
      return r.fail(
          fmt::format("ray depth {} is not from {} to {}", ri.maxDepth, kMinDepth, kMaxDepth));
    ri.renderer = f[1];
    ri.output = f[4];
  } else if (key == "material") {
    Material mat;
    if (f.size() != 10 || !parseVec(f[2], mat.colour) || !parseDouble(f[3], mat.surface) ||
        !parseDouble(f[4], mat.reflection) || !parseDouble(f[5], mat.mirror) ||
        !parseDouble(f[6], mat.translucency) || !parseDouble(f[7], mat.attenRate) ||
        !parseDouble(f[8], mat.refraction) || !q[9])
      return r.fail(
          "expected 'material NAME R,G,B SURFACE REFLECTION MIRROR TRANSLUCENCY ATTEN_RATE "
          "REFRACTION \"TEXTURE\"'");
    mat.name = f[1];
    mat.texture = f[9];
    m.materials.push_back(std::move(mat));
  } else if (key == "model") {
    if (f.size() != 2) return r.fail("expected 'model NAME'");
    if (findModel(f[1])) return r.fail(fmt::format("model '{}' is listed twice", f[1]));
    m.models.push_back({f[1], {}, {}});
  } else if (key == "primitive") {
    Primitive p;
    auto shape = f.size() == 7 ? shapeNamed(f[2]) : std::nullopt;
    if (!shape || !parseVec(f[3], p.centre) || !parseVec(f[4], p.rotation) ||
        !parseVec(f[5], p.scale) || !parseDouble(f[6], p.tube))
      return r.fail("expected 'primitive NAME SHAPE CENTRE ROTATION SCALE TUBE'");
    if (m.models.empty() || !m.models.back().displays.empty())
      return r.fail("a 'primitive' line belongs after its 'model' line, before its displays");
    p.name = f[1];
    p.shape = *shape;
    m.models.back().primitives.push_back(std::move(p));
  } else if (key == "display") {
    if (m.models.empty()) return r.fail("a 'display' line belongs after its 'model' line");
    if (f.size() < 3) return r.fail("expected 'display MATERIAL EXPRESSION'");
    if (std::none_of(m.materials.begin(), m.materials.end(),
                     [&](const Material& x) { return x.name == f[1]; }))
      return r.fail(fmt::format("display made of '{}', which is not a listed material", f[1]));
    Display d;
    d.material = f[1];
    size_t i = 2;
    std::string why;
    if (parseShape(f, i, m.models.back(), d.shape, why) < 0) return r.fail(why);
    if (i != f.size())
      return r.fail("a display's expression is malformed (prefix: + * - and primitive names)");
    m.models.back().displays.push_back(std::move(d));
  } else if (key == "ground") {
    if (f.size() != 2 || !parseDouble(f[1], m.stage.ground)) return r.fail("expected 'ground H'");
  } else if (key == "plan") {
    if (f.size() != 3 || !(f[1] == "perspective" || f[1] == "parallel") ||
        !parseDouble(f[2], m.stage.viewerHeight))
      return r.fail("expected 'plan perspective|parallel HEIGHT'");
    m.stage.parallelPlan = f[1] == "parallel";
  } else if (key == "background") {
    if (f.size() != 2 || !parseVec(f[1], m.stage.background))
      return r.fail("expected 'background R,G,B'");
  } else if (key == "ambient") {
    if (f.size() != 2 || !parseVec(f[1], m.stage.ambient))
      return r.fail("expected 'ambient R,G,B'");
  } else if (key == "fog") {
    if (f.size() != 2 || !parseDouble(f[1], m.stage.fog)) return r.fail("expected 'fog DENSITY'");
  } else if (key == "place") {
    Placed p;
    if (f.size() != 3 || !parseVec(f[2], p.at)) return r.fail("expected 'place MODEL X,Y,Z'");
    if (!findModel(f[1]))
      return r.fail(fmt::format("place names model '{}', which is not listed", f[1]));
    p.model = f[1];
    m.stage.models.push_back(std::move(p));
  } else if (key == "light") {
    LightInfo l;
    if (f.size() != 6 || !object(f[1], ObjectKind::Light, l.object) || !parseVec(f[3], l.colour) ||
        !parseDouble(f[5], l.spotAngle))
      return r.fail("expected 'light NAME TYPE R,G,B DIRECTION|heading ANGLE' for a light object");
    if (auto type = lightTypeNamed(f[2]))
      l.type = *type;
    else
      return r.fail(fmt::format("unknown light type '{}'", f[2]));
    if (f[4] == "heading")
      l.aimByHeading = true;
    else if (!parseVec(f[4], l.direction))
      return r.fail("a light's direction is malformed");
    if (!m.lights.empty() && m.lights.back().object >= l.object)
      return r.fail(
          fmt::format("light '{}' is out of order: 'light' lines follow the object "
                      "lines' order, one per light",
                      f[1]));
    m.lights.push_back(l);
  } else if (key == "cast") {
    CastInfo c;
    if (f.size() != 4 || !object(f[1], ObjectKind::Cast, c.object) || !parseVec(f[2], c.pivot))
      return r.fail("expected 'cast NAME PIVOT SCHEME' for a cast object");
    if (f[3] != "-")
      for (const auto& item : split(f[3], ';')) {
        auto eq = item.find('=');
        if (eq == std::string::npos || eq == 0 || eq + 1 == item.size())
          return r.fail("bad scheme (FROM=TO;…)");
        c.scheme.push_back({item.substr(0, eq), item.substr(eq + 1)});
      }
    if (!m.cast.empty() && m.cast.back().object >= c.object)
      return r.fail(
          fmt::format("cast member '{}' is out of order: 'cast' lines follow the "
                      "object lines' order, one per cast member",
                      f[1]));
    m.cast.push_back(std::move(c));
  }
  return true;
}

}  // namespace

std::optional<Table> read(const std::string& text, ReadError& error) {
  Reader r{text, 0, 0, error, {}, {}};
  Table t;
  auto header = [&](const char* key) -> std::optional<std::vector<std::string>> {
    if (!r.next()) {
      r.fail(fmt::format("expected '{}', found the end of the table", key));
      return {};
    }
    auto w = words(r.line);
    if (w.empty() || w[0] != key) {
      r.fail(fmt::format("expected '{}'", key));
      return {};
    }
    return w;
  };
  auto w = header("ctl-table");
  if (!w) return {};
  int version = 0;
  if (w->size() != 2 || !parseInt((*w)[1], version))
    return r.fail("bad 'ctl-table' line"), std::nullopt;
  // Version 1 numbered its objects. A table is made from its script, so rather than keep a
  // second reader an old table is refused, with the way to a new one.
  if (version < kVersion)
    return r.fail(fmt::format("table version {} was written by an older ctl (this ctl reads "
                              "version {}): compile the script again with 'ctl compile'",
                              version, kVersion)),
           std::nullopt;
  if (version != kVersion)
    return r.fail(fmt::format("table version {} is not supported (this ctl reads version {})",
                              version, kVersion)),
           std::nullopt;
  // scene N "title"
  if (!r.next() || r.line.rfind("scene ", 0) != 0)
    return r.fail("expected 'scene N \"title\"'"), std::nullopt;
  {
    size_t q = r.line.find('"');
    if (q == std::string::npos || r.line.back() != '"' || q == r.line.size() - 1)
      return r.fail("expected 'scene N \"title\"'"), std::nullopt;
    if (q < 7 || !parseInt(r.line.substr(6, q - 7), t.sceneNumber))
      return r.fail("bad scene number"), std::nullopt;
    if (t.sceneNumber < 0 || t.sceneNumber > kMaxSceneNumber)
      return r.fail(fmt::format("scene number {} is not from 0 to {}", t.sceneNumber,
                                kMaxSceneNumber)),
             std::nullopt;
    std::string body = r.line.substr(q + 1, r.line.size() - q - 2);
    for (size_t i = 0; i < body.size(); ++i) {
      if (body[i] == '\\' && i + 1 < body.size()) {
        ++i;
        t.title += body[i] == 'n' ? '\n' : body[i];
      } else {
        t.title += body[i];
      }
    }
  }
  if (!(w = header("set")) || w->size() != 2) return r.fail("expected 'set NAME'"), std::nullopt;
  t.set = (*w)[1];
  if (!(w = header("frames")) || w->size() != 3 || !parseInt((*w)[1], t.firstFrame) ||
      !parseInt((*w)[2], t.lastFrame))
    return r.fail("expected 'frames FIRST LAST'"), std::nullopt;
  // The script's `start` and `end` ranges: a frame past them would loop a renderer for ever.
  for (int f : {t.firstFrame, t.lastFrame})
    if (f < 0 || f > kMaxFrame)
      return r.fail(fmt::format("frame {} is not from 0 to {}", f, kMaxFrame)), std::nullopt;
  if (t.lastFrame < t.firstFrame)
    return r.fail(fmt::format("the scene ends (frame {}) before it starts (frame {})", t.lastFrame,
                              t.firstFrame)),
           std::nullopt;
  if (!(w = header("fps")) || w->size() != 2 || !parseDouble((*w)[1], t.fps))
    return r.fail("expected 'fps N'"), std::nullopt;
  if (t.fps < kMinFps || t.fps > kMaxFps)
    return r.fail(fmt::format("frame rate {} is not from {} to {}", formatNumber(t.fps), kMinFps,
                              kMaxFps)),
           std::nullopt;
  if (!(w = header("field")) || w->size() != 2) return r.fail("expected 'field H:W'"), std::nullopt;
  {
    auto f = split((*w)[1], ':');
    if (f.size() != 2 || !parseInt(f[0], t.fieldH) || !parseInt(f[1], t.fieldW))
      return r.fail("expected 'field H:W'"), std::nullopt;
    // §4.5: a height to width ratio; 0 would divide the image height by zero.
    if (t.fieldH < 1 || t.fieldW < 1 || t.fieldH > kMaxFieldPart || t.fieldW > kMaxFieldPart)
      return r.fail(fmt::format("a field ratio is two whole numbers from 1 to {}, not {}:{}",
                                kMaxFieldPart, t.fieldH, t.fieldW)),
             std::nullopt;
  }
  if (!(w = header("width")) || w->size() != 2 || !parseInt((*w)[1], t.width))
    return r.fail("expected 'width N'"), std::nullopt;
  if (t.width < kMinWidth || t.width > kMaxWidth)
    return r.fail(
               fmt::format("image width {} is not from {} to {}", t.width, kMinWidth, kMaxWidth)),
           std::nullopt;
  bool columns = false;
  while (r.next()) {
    auto f = words(r.line);
    if (!columns) {
      if (f.empty()) return r.fail("unexpected empty line"), std::nullopt;
      if (f[0] == "object") {
        ObjectInfo o;
        if (f.size() != 4) return r.fail("expected 'object NAME KIND MODEL'"), std::nullopt;
        if (auto kind = kindNamed(f[2]))
          o.kind = *kind;
        else
          return r.fail(fmt::format("unknown object kind '{}'", f[2])), std::nullopt;
        o.name = f[1];
        o.model = f[3];
        o.code = int(t.objects.size()) + 1;  // codes are the object lines' order, in memory only
        if (!r.codes.emplace(o.name, o.code).second)
          return r.fail(fmt::format("object '{}' is listed twice", o.name)), std::nullopt;
        t.objects.push_back(o);
      } else if (f[0] == "shot") {
        Shot s;
        if (f.size() != 4 || !parseInt(f[2], s.first) || !parseInt(f[3], s.last))
          return r.fail("expected 'shot CAMERA FIRST LAST'"), std::nullopt;
        s.camera = f[1];
        auto it = r.codes.find(s.camera);
        if (it == r.codes.end() || t.objects[size_t(it->second - 1)].kind != ObjectKind::Camera)
          return r.fail(fmt::format("shot of '{}', which is not a camera listed above", s.camera)),
                 std::nullopt;
        if (s.first > s.last || s.first < t.firstFrame || s.last > t.lastFrame)
          return r.fail(fmt::format("shot frames {}..{} are not a range within the scene's {}..{}",
                                    s.first, s.last, t.firstFrame, t.lastFrame)),
                 std::nullopt;
        t.shots.push_back(s);
      } else if (f[0] == "render" || f[0] == "material" || f[0] == "model" || f[0] == "primitive" ||
                 f[0] == "display" || f[0] == "ground" || f[0] == "plan" || f[0] == "background" ||
                 f[0] == "ambient" || f[0] == "fog" || f[0] == "place" || f[0] == "light" ||
                 f[0] == "cast") {
        if (!readModelLine(r, t)) return std::nullopt;
      } else if (r.line == kColumns) {
        columns = true;
      } else {
        return r.fail(fmt::format("unexpected '{}'", f[0])), std::nullopt;
      }
      continue;
    }
    if (f.size() != kColumnCount)
      return r.fail(fmt::format("a row has {} columns, not {}", f.size(), kColumnCount)),
             std::nullopt;
    Row row;
    int vis = 0;
    bool ok = parseInt(f[0], row.frame) && parseDouble(f[2], row.position[0]) &&
              parseDouble(f[3], row.position[1]) && parseDouble(f[4], row.position[2]) &&
              parseDouble(f[5], row.heading) && parseDouble(f[6], row.tilt) &&
              parseDouble(f[7], row.zoom) && parseDouble(f[8], row.screen) &&
              parseDouble(f[9], row.intensity) && parseDouble(f[11], row.scale) &&
              parseDouble(f[12], row.squash) && parseVec(f[13], row.squashAxis) &&
              parseDouble(f[14], row.rotation) && parseVec(f[15], row.rotationAxis) &&
              parseInt(f[16], vis) && (vis == 0 || vis == 1);
    if (!ok) return r.fail("a row has a malformed number"), std::nullopt;
    // The frame transform (docs/table-format.md) takes the square root of the squash and
    // its axes as unit: a scale or squash of 0, or an axis of length 0, is NaN geometry.
    if (row.scale <= 0 || row.squash <= 0)
      return r.fail(fmt::format("a row's scale ({}) and squash ({}) must be more than 0",
                                formatNumber(row.scale), formatNumber(row.squash))),
             std::nullopt;
    for (const Vec3* axis : {&row.squashAxis, &row.rotationAxis}) {
      const double len =
          std::sqrt((*axis)[0] * (*axis)[0] + (*axis)[1] * (*axis)[1] + (*axis)[2] * (*axis)[2]);
      if (!(std::fabs(len - 1) < 1e-3))
        return r.fail(fmt::format("a row's {} {} is not a unit vector",
                                  axis == &row.squashAxis ? "squash_axis" : "rotation_axis",
                                  formatVec(*axis))),
               std::nullopt;
    }
    if (auto it = r.codes.find(f[1]); it != r.codes.end())
      row.object = it->second;
    else
      return r.fail(fmt::format("a row names object '{}', which has no 'object' line", f[1])),
             std::nullopt;
    // Rows by frame, then in the object lines' order, one per object and frame: the runtime
    // finds a frame's rows by binary search, so a row out of order would be lost.
    if (row.frame < t.firstFrame || row.frame > t.lastFrame)
      return r.fail(fmt::format("a row at frame {}, outside the scene's frames {}..{}", row.frame,
                                t.firstFrame, t.lastFrame)),
             std::nullopt;
    if (!t.rows.empty()) {
      const Row& prev = t.rows.back();
      if (row.frame < prev.frame || (row.frame == prev.frame && row.object <= prev.object))
        return r.fail(fmt::format(
                   "row of '{}' at frame {} is out of order: rows go by frame, then in the "
                   "order of the object lines, one per object (after '{}' at frame {})",
                   f[1], row.frame, t.objects[size_t(prev.object - 1)].name, prev.frame)),
               std::nullopt;
    }
    row.pose = f[10];
    row.visible = vis == 1;
    if (f[17] != "-") {
      for (const auto& item : split(f[17], ';')) {
        auto eq = item.find('=');
        if (eq == std::string::npos) return r.fail("bad colour override"), std::nullopt;
        ColourOverride c;
        c.material = item.substr(0, eq);
        auto rgb = split(item.substr(eq + 1), ',');
        if (rgb.size() != 3 || !parseDouble(rgb[0], c.rgb[0]) || !parseDouble(rgb[1], c.rgb[1]) ||
            !parseDouble(rgb[2], c.rgb[2]))
          return r.fail("bad colour override"), std::nullopt;
        row.colours.push_back(c);
      }
    }
    t.rows.push_back(std::move(row));
  }
  if (!columns) return r.fail("the table has no 'columns' line"), std::nullopt;
  return t;
}

}  // namespace ctl::table
