// Which sets and cast members a file puts in the catalogue, and the one-frame tables that
// carry them (compiler/plan/catalogue_entries.h).
#include "compiler/plan/catalogue_entries.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "compiler/sema/check.h"

namespace ctl {
namespace {

struct Checked {
  SourceSet sources;
  Diagnostics diags;
  std::optional<Program> program;
};

std::unique_ptr<Checked> checkScript(const std::string& text) {
  auto c = std::make_unique<Checked>();
  c->program = checkText("menu.ctl", text, c->sources, c->diags);
  return c;
}

std::string messages(const Diagnostics& d) {
  std::string out;
  for (const auto& x : d.all()) out += x.message + "\n";
  return out;
}

std::vector<std::string> labels(const std::vector<CatalogueEntry>& entries) {
  std::vector<std::string> out;
  for (const auto& e : entries) out.push_back(e.label);
  return out;
}

const table::Model* model(const table::Table& t, const std::string& name) {
  for (const auto& m : t.models.models)
    if (m.name == name) return &m;
  return nullptr;
}

const char* kScript = R"(
material red { color (1, 0, 0) }
material blue { color (0, 0, 1) }
material grey { color (0.6, 0.6, 0.6) }
model wall {
  primitive w = cube { center (0, 2, 5); scale (10, 4, 0.2) }
  display w made_of grey
}
model bot {
  primitive body = sphere { center (0, 1, 0) }
  display body made_of red
}
model bot_left {
  primitive body = sphere { center (-0.2, 1, 0) }
  display body made_of red
}
model spare {
  primitive s = cube { center (0, 0.5, 0) }
  display s made_of blue
}
set yard {
  model wall
  ground 0
  light lamp = point { at (0, 8, -10); intensity 0.9 }
}
cast robbie = bot { scheme red = blue; cycle roll = bot bot_left bot }
set alley {
  model wall at (1, 0, 0)
}
)";

TEST(CatalogueEntries, SetsFirstThenCastAndLoneModelsInWrittenOrder) {
  auto c = checkScript(kScript);
  ASSERT_TRUE(c->program) << messages(c->diags);
  const auto entries = catalogueEntries(*c->program, c->sources.files.front().get());
  // `wall` is the sets' and `bot`, `bot_left` robbie's; `spare` is a model to cast, and
  // written before robbie.
  EXPECT_EQ(labels(entries), (std::vector<std::string>{"yard", "alley", "spare", "robbie"}));
  ASSERT_EQ(entries.size(), 4u);
  EXPECT_EQ(entries[0].kind, CatalogueEntry::Kind::set);
  EXPECT_EQ(entries[1].kind, CatalogueEntry::Kind::set);
  EXPECT_EQ(entries[2].kind, CatalogueEntry::Kind::cast);
  EXPECT_EQ(entries[3].kind, CatalogueEntry::Kind::cast);
}

TEST(CatalogueEntries, ASetTableHoldsItsModelsAndLights) {
  auto c = checkScript(kScript);
  ASSERT_TRUE(c->program) << messages(c->diags);
  const auto entries = catalogueEntries(*c->program, c->sources.files.front().get());
  const table::Table& yard = entries[0].table;
  ASSERT_EQ(yard.models.stage.models.size(), 1u);
  EXPECT_EQ(yard.models.stage.models[0].model, "wall");
  ASSERT_TRUE(model(yard, "wall"));
  EXPECT_FALSE(model(yard, "bot"));
  ASSERT_EQ(yard.objects.size(), 1u);
  EXPECT_EQ(yard.objects[0].kind, table::ObjectKind::Light);
  ASSERT_EQ(yard.rows.size(), 1u);
  EXPECT_EQ(yard.rows[0].position, (table::Vec3{0, 8, -10}));
  EXPECT_DOUBLE_EQ(yard.rows[0].intensity, 0.9);
  // No camera: the runtime frames the view.
  EXPECT_TRUE(std::none_of(yard.objects.begin(), yard.objects.end(),
                           [](const auto& o) { return o.kind == table::ObjectKind::Camera; }));
  // The second set is placed where it says, and has no lights of its own.
  const table::Table& alley = entries[1].table;
  ASSERT_EQ(alley.models.stage.models.size(), 1u);
  EXPECT_EQ(alley.models.stage.models[0].at, (table::Vec3{1, 0, 0}));
  EXPECT_TRUE(alley.objects.empty());
}

TEST(CatalogueEntries, ACastTableWearsItsFirstPoseWithItsScheme) {
  auto c = checkScript(kScript);
  ASSERT_TRUE(c->program) << messages(c->diags);
  const auto entries = catalogueEntries(*c->program, c->sources.files.front().get());
  const table::Table& robbie = entries[3].table;
  EXPECT_TRUE(robbie.models.stage.models.empty());
  ASSERT_EQ(robbie.objects.size(), 1u);
  EXPECT_EQ(robbie.objects[0].kind, table::ObjectKind::Cast);
  ASSERT_EQ(robbie.rows.size(), 1u);
  EXPECT_EQ(robbie.rows[0].pose, "bot");
  EXPECT_EQ(robbie.rows[0].position, (table::Vec3{0, 0, 0}));
  ASSERT_EQ(robbie.models.cast.size(), 1u);
  ASSERT_EQ(robbie.models.cast[0].scheme.size(), 1u);
  EXPECT_EQ(robbie.models.cast[0].scheme[0].to, "blue");
  EXPECT_EQ(entries[2].table.rows[0].pose, "spare");
}

TEST(CatalogueEntries, EveryPoseOnRequest) {
  auto c = checkScript(kScript);
  ASSERT_TRUE(c->program) << messages(c->diags);
  CatalogueOptions options;
  options.allPoses = true;
  const auto entries = catalogueEntries(*c->program, c->sources.files.front().get(), options);
  EXPECT_EQ(labels(entries),
            (std::vector<std::string>{"yard", "alley", "spare", "robbie", "robbie: bot_left"}));
  EXPECT_EQ(entries[4].table.rows[0].pose, "bot_left");
}

TEST(CatalogueEntries, ImportedDefinitionsAreNotListed) {
  // The stdlib's materials file defines no models; a script importing a cast file lists
  // only what it defines itself.
  auto c = checkScript(R"(
import "stdlib/cast/pacman.ctl"
cast pac = pac0 { cycle chomp = pac0 pac1 pac2 pac1 }
)");
  ASSERT_TRUE(c->program) << messages(c->diags);
  const auto entries = catalogueEntries(*c->program, c->sources.files.front().get());
  EXPECT_EQ(labels(entries), (std::vector<std::string>{"pac"}));
  ASSERT_TRUE(model(entries[0].table, "pac0"));

  auto materials = checkScript("material plain { color (1, 1, 1) }\n");
  ASSERT_TRUE(materials->program) << messages(materials->diags);
  EXPECT_TRUE(
      catalogueEntries(*materials->program, materials->sources.files.front().get()).empty());
}

}  // namespace
}  // namespace ctl
