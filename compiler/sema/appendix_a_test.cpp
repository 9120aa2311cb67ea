// The Appendix A reader: the thesis' robot head as printed (stdlib/models/robot_head.mdl)
// and one small file for each mistake it reports.
#include "compiler/sema/appendix_a.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

namespace ctl {
namespace {
using namespace decl;

std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct Read {
  std::unique_ptr<SourceFile> file;
  Diagnostics diags;
  ModelFile model;
};

std::unique_ptr<Read> read(const std::string& text, const std::string& path = "test.mdl") {
  auto r = std::make_unique<Read>();
  r->file = std::make_unique<SourceFile>(path, text);
  r->model = readModelFile(*r->file, r->diags);
  return r;
}

std::string messages(const Diagnostics& d) {
  std::string out;
  for (const auto& x : d.all()) out += Diagnostics::render(x);
  return out;
}

// A CSG tree as the thesis writes it, every operation in parentheses.
std::string show(const CsgTree& t, int node, const Model& m) {
  const auto& c = t.nodes[size_t(node)];
  if (c.op == CsgOp::Leaf) return m.primitives[size_t(c.primitive)].name;
  return fmt::format("({} {} {})", show(t, c.left, m), table::csgSymbol(c.op), show(t, c.right, m));
}
std::string show(const CsgTree& t, const Model& m) {
  return show(t, t.root, m);
}

const Primitive* primitive(const Model& m, const std::string& name) {
  for (const auto& p : m.primitives)
    if (p.name == name) return &p;
  return nullptr;
}

TEST(AppendixA, RobotHeadAsPrinted) {
  auto r = read(readAll(CTL_TEST_DATA "/../stdlib/models/robot_head.mdl"), "robot_head.mdl");
  ASSERT_EQ(r->diags.all().size(), 0u) << messages(r->diags);
  const ModelFile& f = r->model;

  ASSERT_EQ(f.materials.size(), 3u);
  EXPECT_EQ(f.materials[0].name, "red_metal");
  EXPECT_EQ(f.materials[0].colour, (Rgb{1, 0, 0}));
  EXPECT_EQ(f.materials[1].name, "black_eyes");
  EXPECT_EQ(f.materials[1].colour, (Rgb{0, 0, 0}));
  EXPECT_EQ(f.materials[2].name, "cornea");
  EXPECT_EQ(f.materials[2].colour, (Rgb{1, 1, 1}));
  for (const auto& m : f.materials) {
    EXPECT_EQ(m.surface, 1.0);
    EXPECT_EQ(m.reflection, 0.0);
    EXPECT_EQ(m.mirror, 0.0);
    EXPECT_EQ(m.translucency, 0.0);
    EXPECT_EQ(m.attenRate, 0.0);
    EXPECT_EQ(m.refraction, 1.0);
  }

  // The thesis prints seven primitives (head, head5, head2, head3, head4 and the eyes).
  const Model& m = f.model;
  ASSERT_EQ(m.primitives.size(), 7u);
  struct Want {
    const char* name;
    Shape kind;
    Vec3 centre, scale;
  };
  const Want want[] = {
      {"head", Shape::Sphere, {0, 1, 0}, {0.7, 0.7, 0.7}},
      {"head5", Shape::Sphere, {0, 1, 0}, {0.675, 0.675, 0.675}},
      {"head2", Shape::Cube, {0, 1.8, 0}, {1.6, 1.6, 1.6}},
      {"head3", Shape::Cube, {0.95, 1.95, -1.4}, {1.8, 1.8, 2.0}},
      {"head4", Shape::Cube, {-0.95, 1.95, -1.4}, {1.8, 1.8, 2.0}},
      {"l_eye", Shape::Sphere, {0.25, 1.25, -0.5}, {0.075, 0.075, 0.075}},
      {"r_eye", Shape::Sphere, {-0.25, 1.25, -0.5}, {0.075, 0.075, 0.075}},
  };
  for (size_t i = 0; i < 7; ++i) {
    const Primitive& p = m.primitives[i];
    EXPECT_EQ(p.name, want[i].name);
    EXPECT_EQ(p.shape, want[i].kind) << p.name;
    EXPECT_EQ(p.centre, want[i].centre) << p.name;
    EXPECT_EQ(p.scale, want[i].scale) << p.name;
    EXPECT_EQ(p.rotation, (Vec3{0, 0, 0})) << p.name;
    EXPECT_TRUE(p.range.valid());
  }
  EXPECT_EQ(primitive(m, "head3")->range.line, 75);  // ranges point into the file

  // `head2 * (head - head5) - head3 - head4`: '*' first, then left to right.
  ASSERT_EQ(m.parts.size(), 4u);
  EXPECT_EQ(show(m.parts[0].shape, m), "(((head2 * (head - head5)) - head3) - head4)");
  EXPECT_EQ(m.parts[0].material, "red_metal");
  EXPECT_EQ(show(m.parts[1].shape, m), "(head2 * head5)");
  EXPECT_EQ(m.parts[1].material, "cornea");
  EXPECT_EQ(show(m.parts[2].shape, m), "l_eye");
  EXPECT_EQ(m.parts[2].material, "black_eyes");
  EXPECT_EQ(show(m.parts[3].shape, m), "r_eye");
  EXPECT_EQ(m.parts[3].material, "black_eyes");

  ASSERT_EQ(f.lights.size(), 2u);
  const Object& point = f.lights[0];
  EXPECT_EQ(point.kind, ObjectKind::Light);
  EXPECT_EQ(point.name, "light1");
  EXPECT_EQ(point.lightType, LightType::Point);
  EXPECT_EQ(point.position, (Vec3{-8, 10, -21}));
  EXPECT_EQ(point.intensity, 1.0);
  EXPECT_EQ(point.colour, (Rgb{1, 1, 1}));
  const Object& sun = f.lights[1];
  EXPECT_EQ(sun.name, "light2");
  EXPECT_EQ(sun.lightType, LightType::Infinite);
  EXPECT_EQ(sun.position, (Vec3{0, 10, -21}));
  double len = std::sqrt(10.0 * 10 + 21 * 21);
  EXPECT_NEAR(sun.direction[0], 0, 1e-12);
  EXPECT_NEAR(sun.direction[1], -10 / len, 1e-12);
  EXPECT_NEAR(sun.direction[2], 21 / len, 1e-12);

  ASSERT_TRUE(f.background && f.fog);
  EXPECT_EQ(*f.background, (Rgb{0, 0, 0}));
  EXPECT_EQ(*f.fog, 0.0);
  EXPECT_EQ(f.camera.xmax, 256);
  EXPECT_EQ(f.camera.ymax, 256);
  EXPECT_EQ(f.camera.screen, (Vec3{1, 1, 1}));
  EXPECT_EQ(f.camera.view, (Vec3{0, 1, -6}));
  EXPECT_EQ(f.camera.sceneCentre, (Vec3{0, 1, 0}));
  EXPECT_EQ(f.camera.screenRotation, 0.0);
  EXPECT_TRUE(f.hasLighting() && f.hasCamera());
}

TEST(AppendixA, NumbersSpacesCommentsAndLayout) {
  auto r = read(
      "// a comment line\n"
      "MATERIAL   m   # after the name\n"
      "\tCOLOR .95   1.   -0.0\n"
      "\n"
      "PRIMITIVE a\r\n"
      "NAME CYLINDER\n"
      "CENTER +1 -8.0 1e1\n"
      "ROTATION 90y -45.5x\n"
      "SCALE 1 2 3\n"
      "PRIMITIVE b\n"
      "NAME TORUS\n"
      "DISPLAY a*(b+a)-\n"
      "\n"
      "  # a comment inside\n"
      "(a\n"
      "+ b)  MADE_OF m\n");
  ASSERT_EQ(r->diags.all().size(), 0u) << messages(r->diags);
  const Model& m = r->model.model;
  EXPECT_EQ(r->model.materials[0].colour, (Rgb{0.95, 1, 0}));
  EXPECT_EQ(m.primitives[0].shape, Shape::Cylinder);
  EXPECT_EQ(m.primitives[0].centre, (Vec3{1, -8, 10}));
  EXPECT_EQ(m.primitives[0].rotation, (Vec3{-45.5, 90, 0}));
  EXPECT_EQ(m.primitives[0].scale, (Vec3{1, 2, 3}));
  EXPECT_EQ(m.primitives[1].shape, Shape::Torus);
  ASSERT_EQ(m.parts.size(), 1u);
  EXPECT_EQ(show(m.parts[0].shape, m), "((a * (b + a)) - (a + b))");
  EXPECT_EQ(m.parts[0].materialRange.line, 16);
  EXPECT_FALSE(r->model.hasLighting());
  EXPECT_FALSE(r->model.hasCamera());
}

TEST(AppendixA, DisplayMayNamePrimitivesBelowIt) {
  auto r = read("MATERIAL m\nDISPLAY s\nMADE_OF m\nPRIMITIVE s\nNAME SPHERE\n");
  ASSERT_EQ(r->diags.all().size(), 0u) << messages(r->diags);
  EXPECT_EQ(r->model.model.parts.size(), 1u);
}

// Each mistake: its code, where it is, and what it says.
struct Mistake {
  const char* text;
  const char* code;
  int line, col;
  const char* says;
};

class AppendixAMistake : public testing::TestWithParam<Mistake> {};

TEST_P(AppendixAMistake, IsReportedAtItsPlace) {
  const Mistake& m = GetParam();
  auto r = read(m.text);
  ASSERT_FALSE(r->diags.all().empty()) << m.text;
  const Diagnostic& d = r->diags.all()[0];
  EXPECT_EQ(d.code, m.code) << messages(r->diags);
  EXPECT_EQ(d.range.line, m.line) << messages(r->diags);
  EXPECT_EQ(d.range.col, m.col) << messages(r->diags);
  EXPECT_NE(d.message.find(m.says), std::string::npos) << messages(r->diags);
  EXPECT_EQ(r->diags.errorCount(), 1u) << "one mistake, one error:\n" << messages(r->diags);
}

INSTANTIATE_TEST_SUITE_P(
    Reader, AppendixAMistake,
    testing::Values(
        Mistake{"COLOUR 1 0 0\n", "unknown-keyword", 1, 1, "did you mean 'COLOR'?"},
        Mistake{"MATERIAL m\ncolor 1 0 0\n", "unknown-keyword", 2, 1, "did you mean 'COLOR'?"},
        Mistake{"MATERIAL m\nCOLOR 1 0\n", "missing-value", 2, 10, "COLOR needs 3 numbers"},
        Mistake{"MATERIAL\n", "missing-value", 1, 9, "MATERIAL needs a name"},
        Mistake{"MATERIAL m\nCOLOR 1 0.O 0\n", "bad-number", 2, 9, "'0.O' is not a number"},
        Mistake{"MATERIAL m\nCOLOR 1 0 0 0\n", "extra-value", 2, 13, "unexpected '0'"},
        Mistake{"MATERIAL m\nCOLOR 1.5 0 0\n", "out-of-range", 2, 7, "between 0 and 1"},
        Mistake{"MATERIAL m\nSURFACE 1\nSURFACE 0\n", "duplicate-property", 3, 1, "given twice"},
        Mistake{"MATERIAL red metal\n", "bad-name", 1, 10, "write 'red_metal'"},
        Mistake{"COLOR 1 0 0\n", "misplaced", 1, 1, "a field of MATERIAL"},
        Mistake{"PRIMITIVE s\nNAME SPHERE\nCOLOR 1 0 0\n", "misplaced", 3, 1,
                "follows PRIMITIVE 's'"},
        Mistake{"PRIMITIVE s\nNAME BALL\n", "unknown-type", 2, 6, "unknown primitive type 'BALL'"},
        Mistake{"PRIMITIVE s\nNAME BALL\n", "unknown-type", 2, 6, "the types are CONE, CUBE"},
        Mistake{"PRIMITIVE s\nNAME sphere\n", "unknown-type", 2, 6, "did you mean 'SPHERE'?"},
        Mistake{"PRIMITIVE s\nCENTER 0 0 0\n", "missing-value", 1, 11, "has no type"},
        Mistake{"PRIMITIVE s\nNAME CUBE\nROTATION Ox 0y 0z\n", "bad-number", 3, 10, "write '0x'"},
        Mistake{"PRIMITIVE s\nNAME CUBE\nROTATION 0x 0w\n", "bad-value", 3, 13, "with its axis"},
        Mistake{"PRIMITIVE s\nNAME CUBE\nROTATION 0x 5x\n", "duplicate-property", 3, 13, "x angle"},
        Mistake{"PRIMITIVE s\nNAME CUBE\nSCALE 1 2\n", "missing-value", 3, 10, "not two"},
        Mistake{"PRIMITIVE s\nNAME CUBE\nSCALE 0\n", "out-of-range", 3, 7, "more than 0"},
        Mistake{"PRIMITIVE s\nNAME CUBE\nPRIMITIVE s\nNAME CUBE\n", "duplicate-name", 3, 11,
                "already defined"},
        Mistake{"MATERIAL m\nMATERIAL m\n", "duplicate-name", 2, 10, "already defined"},
        Mistake{"MATERIAL m\nPRIMITIVE s\nNAME SPHERE\nDISPLAY s - t\nMADE_OF m\n", "unknown-name",
                4, 13, "unknown primitive 't' in DISPLAY"},
        Mistake{"MATERIAL metal\nPRIMITIVE s\nNAME SPHERE\nDISPLAY s\nMADE_OF metl\n",
                "unknown-name", 5, 9, "unknown material 'metl' in MADE_OF; did you mean 'metal'?"},
        Mistake{"MATERIAL m\nPRIMITIVE s\nNAME SPHERE\nDISPLAY s\n", "missing-value", 4, 1,
                "has no MADE_OF"},
        Mistake{"MATERIAL m\nPRIMITIVE s\nNAME SPHERE\nDISPLAY s -\nMADE_OF m\n", "bad-expression",
                4, 11, "ends with '-'"},
        Mistake{"MATERIAL m\nPRIMITIVE s\nNAME SPHERE\nDISPLAY (s - s\nMADE_OF m\n",
                "bad-expression", 4, 9, "not closed"},
        Mistake{"MATERIAL m\nPRIMITIVE s\nNAME SPHERE\nDISPLAY s s\nMADE_OF m\n", "bad-expression",
                4, 11, "expected an operator"},
        Mistake{"MATERIAL m\nPRIMITIVE s\nNAME SPHERE\nDISPLAY s )\nMADE_OF m\n", "bad-expression",
                4, 11, "this ')' closes nothing"},
        Mistake{"MATERIAL m\nPRIMITIVE s\nNAME SPHERE\nDISPLAY ( )\nMADE_OF m\n", "bad-expression",
                4, 11, "expected a primitive before ')'"},
        Mistake{"MATERIAL m\nPRIMITIVE s\nNAME SPHERE\nDISPLAY s + * s\nMADE_OF m\n",
                "bad-expression", 4, 13, "expected a primitive before '*'"},
        Mistake{"MATERIAL m\nPRIMITIVE s\nNAME SPHERE\nDISPLAY (s s)\nMADE_OF m\n",
                "bad-expression", 4, 9, "this '(' is not closed"},
        Mistake{"MATERIAL m\nPRIMITIVE s\nNAME SPHERE\nDISPLAY\nMADE_OF m\n", "missing-value", 4, 8,
                "needs an expression"},
        Mistake{"MADE_OF m\n", "misplaced", 1, 1, "follows a DISPLAY"},
        Mistake{"LT_TYPE 2\nLT_ORIGIN 0 1 0\n", "out-of-range", 1, 9, "1 (a point light) or 0"},
        Mistake{"LT_INTENSITY 1\n", "misplaced", 1, 1, "a field of a light"},
        Mistake{"LT_TYPE 1\nLT_INTENSITY 1\n", "missing-value", 1, 1, "no LT_ORIGIN"},
        Mistake{"LT_TYPE 0\nLT_ORIGIN 0 0 0\n", "out-of-range", 2, 1, "cannot be 0 0 0"},
        Mistake{"XMAX 256.5\n", "bad-number", 1, 6, "whole number"},
        Mistake{"XMAX 256\nXMAX 256\n", "duplicate-property", 2, 1, "given twice in this file"},
        Mistake{"FOG\n", "missing-value", 1, 4, "FOG needs a number"}));

TEST(AppendixA, MistakesKeepWhatCanBeRead) {
  // A bad COLOR does not lose the material, so its MADE_OF is not reported again.
  auto r = read("MATERIAL m\nCOLOR x 0 0\nPRIMITIVE s\nNAME SPHERE\nDISPLAY s\nMADE_OF m\n");
  EXPECT_EQ(r->diags.errorCount(), 1u) << messages(r->diags);
  EXPECT_EQ(r->model.model.parts.size(), 1u);
}

TEST(AppendixA, DiagnosticsShowTheFilesLine) {
  auto r = read("MATERIAL m\nCOLR 1 0 0\n", "lib/bad.mdl");
  ASSERT_EQ(r->diags.all().size(), 1u);
  EXPECT_EQ(Diagnostics::render(r->diags.all()[0]),
            "lib/bad.mdl:2:1: error: unknown keyword 'COLR'; did you mean 'COLOR'?\n"
            "  COLR 1 0 0\n"
            "  ^~~~\n");
}

TEST(AppendixA, EveryKeywordIsDocumented) {
  std::string doc = readAll(CTL_TEST_DATA "/../docs/model-files.md");
  ASSERT_FALSE(doc.empty());
  for (const auto& k : modelFileKeywords())
    EXPECT_NE(doc.find("| `" + k + "` |"), std::string::npos)
        << k << " has no row in docs/model-files.md";
}

}  // namespace
}  // namespace ctl

namespace ctl {
namespace {

std::string repeated(const std::string& s, size_t n) {
  std::string out;
  for (size_t i = 0; i < n; ++i) out += s;
  return out;
}

const char* const kOnePrimitive = "MATERIAL m\nPRIMITIVE s\nNAME SPHERE\n";

// Found by tests/fuzz/fuzz_model: a keyword holding a stray byte (0xb5) was echoed into the
// "unknown keyword" message, which was then not UTF-8. Now one error at the byte.
TEST(AppendixA, InvalidUtf8IsOneErrorAtTheFirstBadByte) {
  auto r =
      read(std::string("MATERIAL m\nCOLOR 1.0 0.0 0.0\nDISP\xb5"
                       "AY s\nMADE_OF m\n"));
  ASSERT_EQ(r->diags.errorCount(), 1u) << messages(r->diags);
  const Diagnostic& d = r->diags.all()[0];
  EXPECT_EQ(d.code, "invalid-utf8");
  EXPECT_EQ(d.range.line, 3);
  EXPECT_EQ(d.range.col, 5);
  EXPECT_EQ(d.message, "invalid UTF-8 (byte 0xb5); model files must be UTF-8 text");
}

// The scripts' limits (compiler/syntax/parse.h): 64 levels of '(' and 4096 terms, at
// the limit and one past it; past it, one error at the word, not a stack overflow.
TEST(AppendixA, DisplayNestingAtTheLimitReads) {
  auto r = read(std::string(kOnePrimitive) + "DISPLAY " + repeated("(", 64) + "s" +
                repeated(")", 64) + "\nMADE_OF m\n");
  EXPECT_EQ(r->diags.all().size(), 0u) << messages(r->diags);
  EXPECT_EQ(r->model.model.parts.size(), 1u);
}

TEST(AppendixA, DisplayNestingPastTheLimitIsOneError) {
  for (size_t depth : {65u, 100000u}) {
    auto r = read(std::string(kOnePrimitive) + "DISPLAY " + repeated("(", depth) + "s" +
                  repeated(")", depth) + "\nMADE_OF m\n");
    ASSERT_EQ(r->diags.errorCount(), 1u) << messages(r->diags);
    const Diagnostic& d = r->diags.all()[0];
    EXPECT_EQ(d.code, "too-deep");
    EXPECT_EQ(d.range.line, 4);
    EXPECT_EQ(d.range.col, 9 + 64);  // the 65th '('
    EXPECT_NE(d.message.find("nesting deeper than 64 levels of '('"), std::string::npos);
  }
}

TEST(AppendixA, DisplayTermsAtTheLimitRead) {
  auto r =
      read(std::string(kOnePrimitive) + "DISPLAY s" + repeated(" + s", 4095) + "\nMADE_OF m\n");
  EXPECT_EQ(r->diags.all().size(), 0u) << messages(r->diags);
  EXPECT_EQ(r->model.model.parts.size(), 1u);
}

TEST(AppendixA, DisplayTermsPastTheLimitAreOneError) {
  for (size_t terms : {4097u, 200000u}) {
    auto r = read(std::string(kOnePrimitive) + "DISPLAY s" + repeated(" + s", terms - 1) +
                  "\nMADE_OF m\n");
    ASSERT_EQ(r->diags.errorCount(), 1u) << messages(r->diags);
    const Diagnostic& d = r->diags.all()[0];
    EXPECT_EQ(d.code, "too-deep");
    EXPECT_EQ(d.range.line, 4);
    EXPECT_EQ(d.range.col, 9 + 4 * 4096);  // the 4097th term
    EXPECT_NE(d.message.find("more than 4096 terms"), std::string::npos);
  }
}

// A display continued over lines reads as the language's display: '*' first, then
// '+' and '-' from the left.
TEST(AppendixA, DisplayReadsAsTheScriptsDisplay) {
  auto r = read(std::string(kOnePrimitive) +
                "PRIMITIVE t\nNAME CUBE\nDISPLAY s - t * s +\n t - (s\n + t)\nMADE_OF m\n");
  ASSERT_EQ(r->diags.all().size(), 0u) << messages(r->diags);
  ASSERT_EQ(r->model.model.parts.size(), 1u);
  EXPECT_EQ(show(r->model.model.parts[0].shape, r->model.model), "(((s - (t * s)) + t) - (s + t))");
}

}  // namespace
}  // namespace ctl
