// The .usda export checked by a strict parser of the subset it writes (no USD library is
// packaged for Debian 12: docs/export.md) and by a golden file for a small scene.
#include "runtime/export/usda_export.h"

#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "runtime/export/export_test_scene.h"

namespace ctl::runtime {
namespace {

// ---------------------------------------------------------------- the subset's parser
// file   := "#usda 1.0" "(" (key "=" value)* ")" prim*
// prim   := "def" TYPE STRING ["(" "prepend" "apiSchemas" "=" "[" STRING… "]" ")"] "{" item* "}"
// item   := prim | "rel" NAME "=" PATH | ["uniform"] TYPE ["[" "]"] NAME ["=" value]
//         | … NAME ".timeSamples" "=" "{" (NUMBER ":" value ",")* "}" | … NAME ".connect" "=" PATH
// Values are checked against their type; every path must name a prim (or a prim's
// property) of the file; time samples are increasing and within the stage's time codes.
struct Token {
  enum Kind { Punct, Name, String, Number, Path } kind;
  std::string text;
};

std::vector<Token> tokens(const std::string& s, size_t from) {
  std::vector<Token> out;
  size_t i = from;
  while (i < s.size()) {
    const char c = s[i];
    if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
    } else if (c == '"') {
      size_t j = i + 1;
      std::string text;
      while (j < s.size() && s[j] != '"') {
        if (s[j] == '\\') ++j;
        text += s[j++];
      }
      if (j >= s.size()) throw std::runtime_error("unterminated string");
      out.push_back({Token::String, text});
      i = j + 1;
    } else if (c == '<') {
      const size_t j = s.find('>', i);
      if (j == std::string::npos) throw std::runtime_error("unterminated path");
      out.push_back({Token::Path, s.substr(i + 1, j - i - 1)});
      i = j + 1;
    } else if (std::isdigit(static_cast<unsigned char>(c)) || c == '-') {
      size_t j = i + 1;
      while (j < s.size() && (std::isalnum(static_cast<unsigned char>(s[j])) || s[j] == '.' ||
                              s[j] == '-' || s[j] == '+'))
        ++j;
      const std::string text = s.substr(i, j - i);
      char* end = nullptr;
      std::strtod(text.c_str(), &end);
      if (*end) throw std::runtime_error("bad number '" + text + "'");
      out.push_back({Token::Number, text});
      i = j;
    } else if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      size_t j = i;
      while (j < s.size() && (std::isalnum(static_cast<unsigned char>(s[j])) || s[j] == '_' ||
                              s[j] == ':' || s[j] == '.'))
        ++j;
      out.push_back({Token::Name, s.substr(i, j - i)});
      i = j;
    } else if (std::string("()[]{}=,:").find(c) != std::string::npos) {
      out.push_back({Token::Punct, std::string(1, c)});
      ++i;
    } else {
      throw std::runtime_error(std::string("unexpected character '") + c + "'");
    }
  }
  return out;
}

struct Stage {
  std::map<std::string, std::string> metadata;
  std::map<std::string, std::string> prims;  // path → type
  // "path.property" → its default value, or its time samples (time → value text)
  std::map<std::string, std::string> values;
  std::map<std::string, std::map<double, std::string>> samples;
  std::vector<std::string> targets;  // every rel and connection target
};

class Parser {
 public:
  explicit Parser(const std::string& text) {
    if (text.rfind("#usda 1.0\n", 0) != 0) throw std::runtime_error("no #usda 1.0 header");
    t_ = tokens(text, 10);
  }

  Stage parse() {
    expect("(");
    static const std::set<std::string> keys = {
        "defaultPrim",   "doc",           "endTimeCode",        "framesPerSecond",
        "metersPerUnit", "startTimeCode", "timeCodesPerSecond", "upAxis"};
    while (!peek(")")) {
      const std::string key = name();
      if (!keys.count(key)) throw std::runtime_error("unknown stage metadata '" + key + "'");
      expect("=");
      st_.metadata[key] = next().text;
    }
    expect(")");
    start_ = std::stod(st_.metadata.at("startTimeCode"));
    end_ = std::stod(st_.metadata.at("endTimeCode"));
    while (i_ < t_.size()) prim("");
    for (const std::string& target : st_.targets) {
      const std::string prim = target.substr(0, target.find('.'));
      if (!st_.prims.count(prim)) throw std::runtime_error("path <" + target + "> names no prim");
      if (prim != target && !st_.values.count(target))
        throw std::runtime_error("path <" + target + "> names no property");
    }
    if (!st_.prims.count("/" + st_.metadata.at("defaultPrim")))
      throw std::runtime_error("no default prim");
    return st_;
  }

 private:
  std::vector<Token> t_;
  size_t i_ = 0;
  Stage st_;
  double start_ = 0, end_ = 0;

  const Token& next() {
    if (i_ >= t_.size()) throw std::runtime_error("the file ends early");
    return t_[i_++];
  }
  bool peek(const std::string& text) const {
    return i_ < t_.size() && t_[i_].text == text && t_[i_].kind != Token::String;
  }
  void expect(const std::string& text) {
    const Token& t = next();
    if (t.text != text || t.kind == Token::String)
      throw std::runtime_error("expected '" + text + "', not '" + t.text + "'");
  }
  std::string name() {
    const Token& t = next();
    if (t.kind != Token::Name) throw std::runtime_error("expected a name, not '" + t.text + "'");
    return t.text;
  }
  std::string string() {
    const Token& t = next();
    if (t.kind != Token::String)
      throw std::runtime_error("expected a string, not '" + t.text + "'");
    return t.text;
  }
  double number() {
    const Token& t = next();
    if (t.kind != Token::Number)
      throw std::runtime_error("expected a number, not '" + t.text + "'");
    return std::stod(t.text);
  }

  // A tuple of n numbers: "(1, 2, 3)".
  std::string tuple(int n) {
    std::string out = "(";
    expect("(");
    for (int k = 0; k < n; ++k) {
      if (k) expect(",");
      out += (k ? ", " : "") + fmt(number());
    }
    expect(")");
    return out + ")";
  }
  static std::string fmt(double v) {
    std::ostringstream s;
    s.precision(12);
    s << v;
    return s.str();
  }

  template <class F>
  std::string list(F item) {
    expect("[");
    std::string out = "[";
    int count = 0;
    while (!peek("]")) {
      if (count++) expect(",");
      out += item() + " ";
    }
    expect("]");
    return out + "]";
  }

  std::string value(const std::string& type) {
    if (type == "float") return fmt(number());
    if (type == "bool") {
      const double b = number();
      if (b != 0 && b != 1) throw std::runtime_error("a bool is 0 or 1");
      return fmt(b);
    }
    if (type == "token") return string();
    if (type == "color3f") return tuple(3);
    if (type == "matrix4d") {
      std::string out = "(";
      expect("(");
      for (int r = 0; r < 4; ++r) {
        if (r) expect(",");
        out += tuple(4);
      }
      expect(")");
      return out + ")";
    }
    if (type == "token[]") return list([&] { return string(); });
    if (type == "int[]")
      return list([&] {
        const double v = number();
        if (v != std::floor(v)) throw std::runtime_error("an int[] holds integers");
        return fmt(v);
      });
    if (type == "point3f[]") return list([&] { return tuple(3); });
    throw std::runtime_error("unknown type '" + type + "'");
  }

  void prim(const std::string& parent) {
    if (name() != "def") throw std::runtime_error("expected def");
    static const std::set<std::string> types = {
        "Xform", "Scope", "Mesh", "Camera", "Material", "Shader", "SphereLight", "DistantLight"};
    const std::string type = name();
    if (!types.count(type)) throw std::runtime_error("unknown prim type '" + type + "'");
    const std::string primName = string();
    const std::string path = parent + "/" + primName;
    if (st_.prims.count(path)) throw std::runtime_error("two prims " + path);
    st_.prims[path] = type;
    if (peek("(")) {
      expect("(");
      if (name() != "prepend" || name() != "apiSchemas")
        throw std::runtime_error("expected prepend apiSchemas");
      expect("=");
      list([&] { return string(); });
      expect(")");
    }
    expect("{");
    while (!peek("}")) {
      if (peek("def")) {
        prim(path);
        continue;
      }
      std::string word = name();
      if (word == "rel") {
        const std::string rel = name();
        expect("=");
        const Token& target = next();
        if (target.kind != Token::Path) throw std::runtime_error("rel " + rel + " needs a path");
        st_.values[path + "." + rel] = target.text;
        st_.targets.push_back(target.text);
        continue;
      }
      if (word == "uniform") word = name();
      std::string type = word;
      if (peek("[")) {
        expect("[");
        expect("]");
        type += "[]";
      }
      std::string property = name();
      const auto dot = property.rfind('.');
      const std::string suffix = dot == std::string::npos ? "" : property.substr(dot + 1);
      if (suffix == "timeSamples" || suffix == "connect") property = property.substr(0, dot);
      const std::string key = path + "." + property;
      if (st_.values.count(key) || st_.samples.count(key))
        throw std::runtime_error("two properties " + key);
      if (!peek("=")) {  // a declared output
        st_.values[key] = "";
        continue;
      }
      expect("=");
      if (suffix == "connect") {
        const Token& target = next();
        if (target.kind != Token::Path) throw std::runtime_error(key + ".connect needs a path");
        st_.values[key] = target.text;
        st_.targets.push_back(target.text);
      } else if (suffix == "timeSamples") {
        expect("{");
        auto& samples = st_.samples[key];
        double last = -1e300;
        while (!peek("}")) {
          const double time = number();
          if (time <= last) throw std::runtime_error(key + ": time samples out of order");
          if (time < start_ || time > end_)
            throw std::runtime_error(key + ": a time sample outside the stage's time codes");
          last = time;
          expect(":");
          samples[time] = value(type);
          expect(",");
        }
        expect("}");
      } else {
        st_.values[key] = value(type);
      }
    }
    expect("}");
    if (type == "Mesh") {  // the indices fit the points and the counts
      const std::string counts = st_.values.at(path + ".faceVertexCounts");
      const std::string indices = st_.values.at(path + ".faceVertexIndices");
      const std::string points = st_.values.at(path + ".points");
      auto words = [](const std::string& s) {
        std::istringstream in(s.substr(1, s.size() - 2));
        std::vector<std::string> w;
        for (std::string x; in >> x;) w.push_back(x);
        return w;
      };
      const auto c = words(counts), ix = words(indices);
      size_t sum = 0;
      for (const auto& x : c) sum += size_t(std::stoi(x));
      if (sum != ix.size())
        throw std::runtime_error(path + ": the face counts do not add up to the indices");
      const size_t n = size_t(std::count(points.begin(), points.end(), '(')) - 0;
      for (const auto& x : ix)
        if (size_t(std::stoi(x)) >= n)
          throw std::runtime_error(path + ": an index past the points");
    }
  }
};

Stage parseUsda(const std::string& text) {
  return Parser(text).parse();
}

std::string smallScene() {
  std::vector<ExportWarning> warnings;
  return writeUsda(exportSceneOf(exportTestTable(), 1, 5), warnings);
}

TEST(UsdaExport, TheSmallSceneMatchesItsGoldenFile) {
  const std::string text = smallScene();
  const std::string golden = std::string(CTL_TEST_DATA) + "/export/small_scene.usda";
  if (std::getenv("CTL_UPDATE_GOLDEN")) {
    std::ofstream(golden, std::ios::binary) << text;
    GTEST_SKIP() << "updated " << golden;
  }
  std::ifstream in(golden, std::ios::binary);
  ASSERT_TRUE(in) << golden << " (refresh with CTL_UPDATE_GOLDEN=1)";
  std::ostringstream expected;
  expected << in.rdbuf();
  EXPECT_EQ(text, expected.str());
}

TEST(UsdaExport, TheStrictParserReadsTheSceneAndItsMotion) {
  const Stage st = parseUsda(smallScene());
  EXPECT_EQ(st.metadata.at("timeCodesPerSecond"), "25");
  EXPECT_EQ(st.metadata.at("metersPerUnit"), "1");
  EXPECT_EQ(st.metadata.at("upAxis"), "Y");
  EXPECT_EQ(st.prims.at("/World/cam"), "Camera");
  EXPECT_EQ(st.prims.at("/World/lamp"), "SphereLight");
  EXPECT_EQ(st.prims.at("/World/bot/pose_block/solid_1"), "Mesh");
  // The lens: 36 mm across at 41 degrees at frame 1, 45 at frame 5.
  const auto& focal = st.samples.at("/World/cam.focalLength");
  EXPECT_NEAR(std::stod(focal.at(1)), 18 / std::tan(41.0 / 2 * 3.14159265358979 / 180), 1e-5);
  EXPECT_NEAR(std::stod(focal.at(5)), 18 / std::tan(45.0 / 2 * 3.14159265358979 / 180), 1e-5);
  // Frame 4 is cut; the poses switch at 5.
  const auto& visible = st.samples.at("/World/bot.visibility");
  EXPECT_EQ(visible.at(3), "inherited");
  EXPECT_EQ(visible.at(4), "invisible");
  EXPECT_EQ(st.samples.at("/World/bot/pose_ballpose.visibility").at(5), "inherited");
  // Frame 1's matrix: heading 10 degrees about the pivot (0, 0.5, 0), at (0.5, 0, 1),
  // z negated: the last row is the translation.
  const std::string m1 = st.samples.at("/World/bot.xformOp:transform").at(1);
  EXPECT_NE(m1.find("(0.5, 0, -1, 1)"), std::string::npos) << m1;
  // The keyed colour is its own material, time-sampled.
  EXPECT_EQ(st.samples.at("/World/Materials/bot_red/Surface.inputs:diffuseColor").size(), 5u);
}

TEST(UsdaExport, TheParserRefusesWhatIsNotTheSubset) {
  const std::string good = smallScene();
  auto broken = [&](const std::string& from, const std::string& to) {
    std::string s = good;
    const size_t at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return s.replace(at, from.size(), to);
  };
  EXPECT_NO_THROW(parseUsda(good));
  EXPECT_THROW(parseUsda(broken("#usda 1.0", "#usda 2.0")), std::runtime_error);
  EXPECT_THROW(parseUsda(broken("def Camera", "def Kamera")), std::runtime_error);
  EXPECT_THROW(parseUsda(broken("rel material:binding = </World/Materials/",
                                "rel material:binding = </World/Nowhere/")),
               std::runtime_error);
  EXPECT_THROW(
      parseUsda(broken("float horizontalAperture = 36", "float horizontalAperture = \"36\"")),
      std::runtime_error);
  EXPECT_THROW(parseUsda(broken("    2: ", "    9: ")), std::runtime_error);  // past the end
  EXPECT_THROW(parseUsda(good.substr(0, good.size() - 3)), std::runtime_error);
}

}  // namespace
}  // namespace ctl::runtime
