// Appendix A files in scripts: `model NAME from "file"` and a set's `lights from "file"`
// load into the same declarations as models and lights written in the language.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "compiler/plan/plan.h"
#include "compiler/sema/check.h"
#include "compiler/sema/model_import.h"

namespace fs = std::filesystem;

namespace ctl {
namespace {
using namespace decl;

const char* kHead = "stdlib/models/robot_head.mdl";  // found through the stdlib root

struct Checked {
  SourceSet sources;
  Diagnostics diags;
  std::optional<Program> program;
  std::string messages() const {
    std::string out;
    for (const auto& d : diags.all()) out += Diagnostics::render(d);
    return out;
  }
};

// `files`: model files written beside the script in a fresh folder.
std::unique_ptr<Checked> check(const std::string& script,
                               const std::map<std::string, std::string>& files = {}) {
  static int n = 0;
  fs::path dir = fs::path(testing::TempDir()) /
                 ("ctl_model_import_" + std::to_string(getpid()) + "_" + std::to_string(++n));
  fs::create_directories(dir);
  for (const auto& [name, text] : files) std::ofstream(dir / name, std::ios::binary) << text;
  auto c = std::make_unique<Checked>();
  c->program = checkText((dir / "test.ctl").string(), script, c->sources, c->diags);
  return c;
}

const char* kSmall =
    "MATERIAL red_metal\nCOLOR 1.0 0.0 0.0\n"
    "PRIMITIVE b\nNAME CUBE\nDISPLAY b\nMADE_OF red_metal\n";

TEST(ModelImport, RobotHeadIsAModelLikeAnyOther) {
  auto c = check(std::string("model head from \"") + kHead + "\"\ncast robot = head\n");
  ASSERT_TRUE(c->program) << c->messages();
  const Program& p = *c->program;
  const Model& m = p.models.at("head");
  EXPECT_EQ(m.name, "head");
  EXPECT_EQ(m.primitives.size(), 7u);
  EXPECT_EQ(m.parts.size(), 4u);
  EXPECT_NE(m.sourceFile.find("robot_head.mdl"), std::string::npos);
  for (const char* name : {"red_metal", "black_eyes", "cornea"})
    EXPECT_TRUE(p.materials.count(name)) << name;
  EXPECT_EQ(p.materials.at("red_metal").colour, (Rgb{1, 0, 0}));
  // Nothing takes the file's lights or camera: one warning, in the file, with a note at the script.
  ASSERT_EQ(c->diags.warningCount(), 1u) << c->messages();
  const Diagnostic& w = c->diags.all()[0];
  EXPECT_EQ(w.code, "unused-model-file-part");
  EXPECT_NE(w.message.find("lighting model and the camera"), std::string::npos);
  EXPECT_EQ(w.range.line, 10);  // XMAX
  ASSERT_EQ(w.notes.size(), 1u);
  EXPECT_EQ(w.notes[0].range.line, 1);
}

TEST(ModelImport, ASetTakesTheLightingModel) {
  auto c = check(std::string("model head from \"") + kHead +
                 "\"\nset studio {\n  model head\n  lights from \"" + kHead + "\"\n  fog 0.5\n}\n");
  ASSERT_TRUE(c->program) << c->messages();
  const SetDef& s = c->program->sets.at("studio");
  ASSERT_EQ(s.lights.size(), 2u);
  EXPECT_EQ(s.lights[0].name, "light1");
  EXPECT_EQ(s.lights[0].lightType, LightType::Point);
  EXPECT_EQ(s.lights[0].position, (Vec3{-8, 10, -21}));
  EXPECT_EQ(s.lights[1].lightType, LightType::Infinite);
  EXPECT_EQ(s.background, (Rgb{0, 0, 0}));
  EXPECT_EQ(s.fog, 0.5);  // the set's own fog wins over the file's FOG 0.0
  // Only the camera is left unused.
  ASSERT_EQ(c->diags.warningCount(), 1u) << c->messages();
  EXPECT_NE(c->diags.all()[0].message.find("the camera of this file"), std::string::npos);
}

TEST(ModelImport, SetLightsDriveTheTableWhenTheScriptHasNone) {
  auto c = check(std::string("scene \"s\" { start 1; end 2; set studio }\nmodel head from \"") +
                 kHead + "\"\nset studio { model head; lights from \"" + kHead +
                 "\" }\ncamera main { at (0, 1, -6) }\ncast robot = head\n");
  ASSERT_TRUE(c->program) << c->messages();
  auto table = plan(*c->program, c->diags);
  ASSERT_TRUE(table) << c->messages();
  int lights = 0;
  for (const auto& o : table->objects) lights += o.kind == table::ObjectKind::Light;
  EXPECT_EQ(lights, 2);
}

TEST(ModelImport, OneFileForTwoModelsSharesItsMaterials) {
  auto c = check("model a from \"pose.mdl\"\nmodel b from \"pose.mdl\"\n", {{"pose.mdl", kSmall}});
  ASSERT_TRUE(c->program) << c->messages();
  EXPECT_EQ(c->program->models.at("a").parts.size(), 1u);
  EXPECT_EQ(c->program->models.at("b").parts.size(), 1u);
  EXPECT_EQ(c->diags.all().size(), 0u) << c->messages();
}

TEST(ModelImport, AnIdenticalScriptMaterialIsTheSameMaterial) {
  for (const char* script :
       {"material red_metal { color (1, 0, 0) }\nmodel a from \"pose.mdl\"\n",
        "model a from \"pose.mdl\"\nmaterial red_metal { color (1, 0, 0) }\n"}) {
    auto c = check(script, {{"pose.mdl", kSmall}});
    EXPECT_TRUE(c->program) << c->messages();
    EXPECT_EQ(c->diags.all().size(), 0u) << c->messages();
  }
}

TEST(ModelImport, ADifferentScriptMaterialIsAnError) {
  auto before = check("material red_metal { color (0.8, 0, 0) }\nmodel a from \"pose.mdl\"\n",
                      {{"pose.mdl", kSmall}});
  EXPECT_FALSE(before->program);
  ASSERT_EQ(before->diags.errorCount(), 1u) << before->messages();
  const Diagnostic& e = before->diags.all()[0];
  EXPECT_EQ(e.message,
            "material 'red_metal' is already defined, differently: its color is (1, 0, 0) here and "
            "(0.8, 0, 0) there");
  EXPECT_EQ(e.range.file->path.substr(e.range.file->path.size() - 8), "pose.mdl");
  ASSERT_EQ(e.notes.size(), 2u);
  EXPECT_EQ(e.notes[0].range.line, 1);  // the script's material

  auto after =
      check("model a from \"pose.mdl\"\nmaterial red_metal { surface 0.5; color (1, 0, 0) }\n",
            {{"pose.mdl", kSmall}});
  EXPECT_FALSE(after->program);
  ASSERT_EQ(after->diags.errorCount(), 1u) << after->messages();
  EXPECT_EQ(after->diags.all()[0].message,
            "material 'red_metal' is already defined by a model file, differently: its surface is "
            "0.5 here and 1 "
            "there");
  EXPECT_EQ(after->diags.all()[0].range.line, 2);
}

TEST(ModelImport, AMaterialNamedLikeAnotherThingIsAnError) {
  auto c = check("track red_metal = polyline (0, 0) (1, 1)\nmodel a from \"pose.mdl\"\n",
                 {{"pose.mdl", kSmall}});
  EXPECT_FALSE(c->program);
  EXPECT_NE(c->messages().find("'red_metal' is already defined (as a track)"), std::string::npos)
      << c->messages();
}

TEST(ModelImport, FilesThatAreMissingOrEmpty) {
  auto missing = check("model a from \"nowhere.mdl\"\ncast c = a\n");
  EXPECT_FALSE(missing->program);
  ASSERT_EQ(missing->diags.errorCount(), 1u)
      << missing->messages();  // the cast's model is still known
  EXPECT_EQ(missing->diags.all()[0].code, "model-file-not-found");
  EXPECT_EQ(missing->diags.all()[0].range.col, 14);

  auto empty =
      check("model a from \"lights.mdl\"\n", {{"lights.mdl", "LT_TYPE 1\nLT_ORIGIN 0 5 0\n"}});
  EXPECT_FALSE(empty->program);
  EXPECT_NE(empty->messages().find("'lights.mdl' displays nothing"), std::string::npos)
      << empty->messages();

  auto dark = check("set s { lights from \"pose.mdl\" }\n", {{"pose.mdl", kSmall}});
  EXPECT_FALSE(dark->program);
  EXPECT_NE(dark->messages().find("'pose.mdl' has no lights"), std::string::npos)
      << dark->messages();
}

TEST(ModelImport, ErrorsInTheFileAreReportedOnce) {
  auto c = check(
      "model a from \"bad.mdl\"\nmodel b from \"bad.mdl\"\nset s { lights from \"bad.mdl\" }\n",
      {{"bad.mdl", "MATERIAL m\nCOLR 1 0 0\nLT_TYPE 1\nLT_ORIGIN 0 1 0\n"}});
  EXPECT_FALSE(c->program);
  EXPECT_EQ(c->diags.errorCount(), 1u) << c->messages();
}

TEST(ModelImport, ASetLightClashesWithTheFilesLight) {
  auto c = check("set s {\n  lights from \"l.mdl\"\n  light light1 = point { at (0, 1, 0) }\n}\n",
                 {{"l.mdl", "LT_TYPE 1\nLT_ORIGIN 0 5 0\n"}});
  EXPECT_FALSE(c->program);
  EXPECT_EQ(c->diags.all()[0].code, "duplicate-name") << c->messages();
  EXPECT_EQ(c->diags.all()[0].range.line, 3) << c->messages();
}

}  // namespace
}  // namespace ctl
