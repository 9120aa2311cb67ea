#include "table/table.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "table/limits.h"

namespace ctl::table {
namespace {

Table sample() {
  Table t;
  t.sceneNumber = 3;
  t.title = "the \"inspection\"";
  t.set = "studio";
  t.firstFrame = 1;
  t.lastFrame = 2;
  t.objects = {{1, ObjectKind::Camera, "main", "-"},
               {2, ObjectKind::Cast, "chief", "robot"},
               {3, ObjectKind::Light, "key", "-"}};
  t.shots = {{"main", 1, 2}};
  Models& m = t.models;
  m.render = {"ray", 4, 6, "renders/the \"inspection\".####.exr"};
  m.materials = {{"black", {0, 0, 0}, 1, 0, 0, 0, 0, 1, ""},
                 {"glass", {0.9, 0.95, 1}, 0.1, 0.8, 0, 0.9, 0.05, 1.5, ""},
                 {"red_metal", {1, 0, 0}, 1, 0.3, 0.1, 0, 0, 1, "textures/rust map.png"}};
  Model robot;
  robot.name = "robot";
  robot.primitives = {{"head", Shape::Sphere, {0, 1, 0}, {0, 0, 0}, {0.7, 0.7, 0.7}, 0.25},
                      {"head5", Shape::Sphere, {0, 1, 0}, {0, 0, 0}, {0.675, 0.675, 0.675}, 0.25},
                      {"head2", Shape::Cube, {0, 1.8, 0}, {0, 0, 0}, {1.6, 1.6, 1.6}, 0.25},
                      {"rim", Shape::Torus, {0, 0, 0}, {90, 0, 0}, {1, 1, 1}, 0.2}};
  // head2 * (head - head5) - rim, operands first as the compiler builds it
  CsgTree helmet;  // one statement each: argument order is unspecified
  const int head2 = csgLeaf(helmet, 2), head = csgLeaf(helmet, 0), head5 = csgLeaf(helmet, 1);
  const int visor = csgCombine(helmet, CsgOp::Difference, head, head5);
  const int shell = csgCombine(helmet, CsgOp::Intersection, head2, visor);
  const int rimLeaf = csgLeaf(helmet, 3);
  csgCombine(helmet, CsgOp::Difference, shell, rimLeaf);
  CsgTree rim;
  csgLeaf(rim, 3);
  robot.displays = {{"red_metal", helmet}, {"black", rim}};
  m.models = {robot};
  m.stage = {0.5, true, 30, {0.1, 0.1, 0.2}, 0.02, {{"robot", {5, 0, 5}}, {"robot", {-5, 0, 5}}}};
  m.stage.ambient = {0.2, 0.15, 0.1};
  m.lights = {{3, LightType::Spot, {1, 0.95, 0.8}, true, {0, -1, 0}, 20}};
  m.cast = {{2, {0, 0.5, 0}, {{"red_metal", "glass"}, {"black", "red_metal"}}}};
  for (int f = 1; f <= 2; ++f) {
    Row cam, cast, light;
    cam.frame = cast.frame = light.frame = f;
    cam.object = 1;
    cam.position = {0, 3, -12};
    cam.heading = 10.5 * f;
    cam.tilt = -2;
    cam.zoom = 45;
    cam.rotation = 1.5;  // camera shake
    cam.rotationAxis = {1, 0, 0};
    cast.object = 2;
    cast.position = {1.0 / 3, 0, 2.0 * f};
    cast.heading = -0.0;
    cast.pose = "robot";
    cast.scale = 1.25;
    cast.squash = 0.8;
    cast.squashAxis = {0, 0.6, 0.8};
    cast.visible = f == 2;
    cast.colours = {{"eyes", {0.5, 0.5, 0.5}}};
    light.object = 3;
    light.position = {-8, 10, -21};
    light.intensity = 0.5 * f;
    t.rows.insert(t.rows.end(), {cam, cast, light});
  }
  return t;
}

TEST(Table, NumbersHaveOneSpelling) {
  EXPECT_EQ(formatNumber(1.0 / 3), "0.333333");
  EXPECT_EQ(formatNumber(-0.0), "0.000000");
  EXPECT_EQ(formatNumber(-1e-9), "0.000000");  // rounds to zero: no "-0.000000"
  EXPECT_EQ(formatNumber(-2.5), "-2.500000");
}

TEST(Table, RoundTripIsByteExact) {
  std::string text = write(sample());
  ReadError err;
  auto back = read(text, err);
  ASSERT_TRUE(back) << err.line << ": " << err.message;
  EXPECT_EQ(write(*back), text);
  EXPECT_EQ(back->title, "the \"inspection\"");
  ASSERT_EQ(back->rows.size(), 6u);
  EXPECT_EQ(back->rows[1].colours[0].material, "eyes");
  EXPECT_FALSE(back->rows[1].visible);
  EXPECT_EQ(back->rows[4].pose, "robot");
  EXPECT_EQ(back->rows[1].squash, 0.8);
  EXPECT_EQ(back->rows[1].squashAxis, (Vec3{0, 0.6, 0.8}));
  EXPECT_EQ(back->rows[0].rotationAxis, (Vec3{1, 0, 0}));
}

TEST(Table, ModelsRoundTrip) {
  Table t = sample();
  ReadError err;
  auto back = read(write(t), err);
  ASSERT_TRUE(back) << err.line << ": " << err.message;
  EXPECT_EQ(back->models, t.models);
  EXPECT_EQ(writeModels(*back), writeModels(t));
  // A light aimed by its direction, a cast member without a scheme, no set.
  t.models.lights[0].aimByHeading = false;
  t.models.lights[0].type = LightType::Infinite;
  t.models.cast[0].scheme.clear();
  t.models.stage = {};
  back = read(write(t), err);
  ASSERT_TRUE(back) << err.line << ": " << err.message;
  EXPECT_EQ(back->models, t.models);
  EXPECT_EQ(write(*back), write(t));
}

TEST(Table, ModelsLayout) {
  std::string text = write(sample());
  for (const char* line : {
           "\nrender ray 4 6 \"renders/the \\\"inspection\\\".####.exr\"\n",
           "\nmaterial red_metal 1.000000,0.000000,0.000000 1.000000 0.300000 0.100000 0.000000 "
           "0.000000 1.000000 \"textures/rust map.png\"\n",
           "\nmaterial black 0.000000,0.000000,0.000000 1.000000 0.000000 0.000000 0.000000 "
           "0.000000 "
           "1.000000 \"\"\n",
           "\nmodel robot\nprimitive head sphere 0.000000,1.000000,0.000000 "
           "0.000000,0.000000,0.000000 0.700000,0.700000,0.700000 0.250000\n",
           "\ndisplay red_metal - * head2 - head head5 rim\ndisplay black rim\n",
           "\nground 0.500000\nplan parallel 30.000000\nbackground 0.100000,0.100000,0.200000\n"
           "ambient 0.200000,0.150000,0.100000\nfog 0.020000\nplace robot "
           "5.000000,0.000000,5.000000\n",
           "\nlight key spot 1.000000,0.950000,0.800000 heading 20.000000\n",
           "\ncast chief 0.000000,0.500000,0.000000 red_metal=glass;black=red_metal\ncolumns ",
       })
    EXPECT_NE(text.find(line), std::string::npos) << line;
}

TEST(Table, HeaderAndRowLayout) {
  std::string text = write(sample());
  EXPECT_EQ(text.substr(0, 12), "ctl-table 2\n");
  EXPECT_NE(text.find("\nobject chief cast robot\n"), std::string::npos);
  EXPECT_NE(
      text.find(
          "\n1 chief 0.333333 0.000000 2.000000 0.000000 0.000000 0.000000 0.000000 0.000000 robot "
          "1.250000 0.800000 0.000000,0.600000,0.800000 0.000000 0.000000,1.000000,0.000000 0 "
          "eyes=0.500000,0.500000,0.500000\n"),
      std::string::npos);
  EXPECT_NE(
      text.find(
          "\n1 main 0.000000 3.000000 -12.000000 10.500000 -2.000000 45.000000 0.000000 0.000000 - "
          "1.000000 1.000000 0.000000,1.000000,0.000000 1.500000 1.000000,0.000000,0.000000 1 -\n"),
      std::string::npos);
}

// The table with `line` added just before its 'columns' line.
std::string withLine(const std::string& table, const std::string& line) {
  std::string t = table;
  return t.insert(t.find("\ncolumns ") + 1, line);
}

TEST(Table, BadTablesSayWhereAndWhy) {
  std::string good = write(sample());
  struct Case {
    std::string text;
    int line;
    std::string message;
  } cases[] = {
      {"", 0, "expected 'ctl-table'"},
      {"ctl-table 9\n", 1, "version 9 is not supported"},
      {"ctl-table 1\nscene 1 \"\"\n", 1,
       "version 1 was written by an older ctl (this ctl reads version 2): compile the script "
       "again with 'ctl compile'"},
      {good.substr(0, good.find("columns")), 0, "no 'columns' line"},
      {good + "1 2 3\n", 0, "a row has 3 columns, not 18"},
      {withLine(good, "display red_metal - head\n"), 0, "expression is malformed"},
      {withLine(good, "display red_metal head nose\n"), 0, "expression is malformed"},
      {withLine(good, "display chrome head\n"), 0, "'chrome', which is not a listed material"},
      {withLine(good, "place desk 0,0,0\n"), 0, "model 'desk', which is not listed"},
      {withLine(good, "light chief point 1,1,1 0,-1,0 30\n"), 0, "for a light object"},
      {withLine(good, "cast key 0,0,0 -\n"), 0, "for a cast object"},
      {withLine(good, "material m 1,1,1 1 0 0 0 0 1 \"open\n"), 0, "not closed"},
      {withLine(good, "render ray 0 4 \"x.png\"\n"), 0,
       "samples per pixel 0 is not from 1 to 1024"},
      {withLine(good, "ambient 0.1\n"), 0, "expected 'ambient R,G,B'"},
      {good + "2 ghost 0 0 0 0 0 0 0 0 - 1 1 0,1,0 0 0,1,0 1 -\n", 0,
       "object 'ghost', which has no 'object' line"},
      {withLine(good, "object main light -\n"), 0, "object 'main' is listed twice"},
      {withLine(good, "light 3 point 1,1,1 0,-1,0 30\n"), 0, "for a light object"},
      {good + "1 main x 0 0 0 0 0 0 0 - 1 1 0,1,0 0 0,1,0 1 -\n", 0, "malformed number"},
      {good + "1 main 0 0 0 0 0 0 0 0 - 1 1 0,1 0 0,1,0 1 -\n", 0, "malformed number"},
  };
  for (const auto& c : cases) {
    ReadError err;
    EXPECT_FALSE(read(c.text, err));
    EXPECT_NE(err.message.find(c.message), std::string::npos) << err.message;
    if (c.line) {
      EXPECT_EQ(err.line, c.line);
    }
  }
}

// The table with its line starting `key ` replaced by `line`.
std::string withReplaced(const std::string& table, const std::string& key,
                         const std::string& line) {
  std::string t = table;
  const size_t at = t.find("\n" + key + " ");
  EXPECT_NE(at, std::string::npos) << key;
  return t.replace(at + 1, t.find('\n', at + 1) - at - 1, line);
}

// One row of the sample table's text (row 0: "1 main …").
std::string rowLine(const std::string& table, int row) {
  size_t at = table.find("\ncolumns ");
  for (int i = 0; i <= row; ++i) at = table.find('\n', at + 1);
  return table.substr(at + 1, table.find('\n', at + 1) - at);
}

// A display of `depth` unions down its left side: "+ + … rim rim … rim".
std::string deepDisplay(int depth) {
  std::string line = "display black";
  for (int i = 0; i < depth; ++i) line += " +";
  for (int i = 0; i <= depth; ++i) line += " rim";
  return line + "\n";
}

// Issue 17: every field has the range the compiler gives it (table/limits.h), the rows
// their order; a table outside them is refused at its line, never rendered.
TEST(Table, FieldsOutsideTheScriptsLimitsAreRefused) {
  const std::string good = write(sample());
  struct Case {
    std::string text;
    int line;
    std::string message;
  } cases[] = {
      {withReplaced(good, "scene", "scene -1 \"x\""), 2,
       "scene number -1 is not from 0 to 1000000"},
      {withReplaced(good, "frames", "frames 40 1"), 4,
       "the scene ends (frame 1) before it starts (frame 40)"},
      {withReplaced(good, "frames", "frames 1 2147483647"), 4,
       "frame 2147483647 is not from 0 to 10000000"},
      {withReplaced(good, "frames", "frames -1 2"), 4, "frame -1 is not from 0 to 10000000"},
      {withReplaced(good, "fps", "fps 0"), 5, "frame rate 0.000000 is not from 1 to 1000"},
      {withReplaced(good, "fps", "fps 1e9"), 5, "is not from 1 to 1000"},
      {withReplaced(good, "field", "field 0:50"), 6,
       "a field ratio is two whole numbers from 1 to 1000, not 0:50"},
      {withReplaced(good, "field", "field -36:50"), 6, "not -36:50"},
      {withReplaced(good, "field", "field 36:1001"), 6, "not 36:1001"},
      {withReplaced(good, "width", "width 0"), 7, "image width 0 is not from 8 to 16384"},
      {withReplaced(good, "width", "width -768"), 7, "image width -768"},
      {withReplaced(good, "width", "width 16385"), 7, "image width 16385"},
      {withReplaced(good, "render", "render ray 2147483647 4 \"x\""), 0,
       "samples per pixel 2147483647 is not from 1 to 1024"},
      {withReplaced(good, "render", "render ray 4 10000 \"x\""), 0,
       "ray depth 10000 is not from 1 to 64"},
      {withReplaced(good, "render", "render ray 4 0 \"x\""), 0, "ray depth 0 is not from 1 to 64"},
      {withReplaced(good, "shot", "shot chief 1 2"), 0,
       "shot of 'chief', which is not a camera listed above"},
      {withReplaced(good, "shot", "shot main 0 2"), 0,
       "shot frames 0..2 are not a range within the scene's 1..2"},
      {withReplaced(good, "shot", "shot main 2 1"), 0, "shot frames 2..1"},
      {withLine(good, "display black + rim nose\n"), 0,
       "a display names 'nose', which is not a primitive of model 'robot'"},
      {withLine(good, deepDisplay(kMaxCsgDepth + 1)), 0,
       fmt::format("a display's shape is more than {} operators deep (the limit)", kMaxCsgDepth)},
      {withLine(good, "light key spot 1,1,1 heading 20\n"), 0, "light 'key' is out of order"},
      {withLine(good, "cast chief 0,0,0 -\n"), 0, "cast member 'chief' is out of order"},
      // rows: a frame past the scene, frame 1's row after frame 2's, a row given twice
      {good + "2147483647 main" + rowLine(good, 0).substr(6), 0,
       "a row at frame 2147483647, outside the scene's frames 1..2"},
      {good + rowLine(good, 0), 0, "row of 'main' at frame 1 is out of order"},
      {good + rowLine(good, 5), 0, "row of 'key' at frame 2 is out of order"},
      {good + "3 main" + rowLine(good, 0).substr(6), 0, "a row at frame 3"},
  };
  for (const auto& c : cases) {
    ReadError err;
    EXPECT_FALSE(read(c.text, err)) << c.message;
    EXPECT_NE(err.message.find(c.message), std::string::npos) << err.message;
    if (c.line) {
      EXPECT_EQ(err.line, c.line) << c.message;
    }
  }
}

TEST(Table, RowsWithNaNGeometryAreRefused) {
  Table t = sample();
  const std::string good = write(t);
  for (auto [change, message] : std::initializer_list<std::pair<void (*)(Row&), const char*>>{
           {[](Row& r) { r.scale = 0; }, "scale (0.000000) and squash (0.800000) must be more"},
           {[](Row& r) { r.squash = -1; }, "must be more than 0"},
           {[](Row& r) {
              r.squashAxis = {0, 0, 0};
            },
            "squash_axis 0.000000,0.000000,0.000000 is not a unit vector"},
           {[](Row& r) {
              r.rotationAxis = {0, 2, 0};
            },
            "rotation_axis 0.000000,2.000000,0.000000"},
       }) {
    Table bad = t;
    change(bad.rows[1]);
    ReadError err;
    EXPECT_FALSE(read(write(bad), err)) << message;
    EXPECT_NE(err.message.find(message), std::string::npos) << err.message;
  }
}

// The limits themselves are accepted: a display kMaxCsgDepth operators deep, the last frame.
TEST(Table, FieldsAtTheLimitsAreRead) {
  std::string text = withLine(write(sample()), deepDisplay(kMaxCsgDepth));
  text = withReplaced(text, "frames", fmt::format("frames 0 {}", kMaxFrame));
  text = withReplaced(text, "render", "render ray 1024 64 \"x\"");
  text = withReplaced(text, "width", "width 16384");
  text = withReplaced(text, "field", "field 1000:1");
  ReadError err;
  auto t = read(text, err);
  ASSERT_TRUE(t) << err.line << ": " << err.message;
  EXPECT_EQ(t->lastFrame, kMaxFrame);
  EXPECT_EQ(t->models.render.samples, kMaxSamples);
  auto back = read(write(*t), err);
  ASSERT_TRUE(back) << err.line << ": " << err.message;
  EXPECT_TRUE(*back == *t);
}

// appendNumber wrote numbers through a 64-character buffer: 1e308 came out as about 1e63.
TEST(Table, LargeNumbersAreWrittenWhole) {
  Table t = sample();
  t.rows[2].position = {1e308, -1e300, 123456789012345.0};
  const std::string row = writeRow(t, t.rows[2]);
  EXPECT_EQ(row.find(' ', row.find("key ") + 4) - (row.find("key ") + 4), 309u + 7) << row;
  ReadError err;
  auto back = read(write(t), err);
  ASSERT_TRUE(back) << err.line << ": " << err.message;
  EXPECT_EQ(back->rows[2].position[0], 1e308);
  EXPECT_EQ(back->rows[2].position[1], -1e300);
  EXPECT_EQ(back->rows[2].position[2], 123456789012345.0);
  EXPECT_EQ(formatNumber(1e308).size(), 309u + 7);
}

}  // namespace
}  // namespace ctl::table

namespace ctl::table {
namespace {

// canonical(v) is exactly what the table's text of v reads back as, on both of its
// paths: away from a half (the fast one) and at or near one (exact ties such as 1/128,
// which formats half to even as 0.007812, and values a hair off a half).
TEST(Table, CanonicalIsTheNumberTheTextReadsBackAs) {
  std::vector<double> values = {0,
                                -0.0,
                                1.0 / 128,
                                -1.0 / 128,
                                3.0 / 128,
                                0.0000005,
                                0.0000015,
                                -0.0000004,
                                1e-300,
                                123456.7890125,
                                1e15 + 0.3,
                                -2.5e11,
                                1.0 / 3,
                                std::nextafter(0.0078125, 1.0),
                                std::nextafter(0.0078125, 0.0)};
  uint64_t x = 88172645463325252ull;  // xorshift: a fixed spread of values and magnitudes
  for (int i = 0; i < 200000; ++i) {
    x ^= x << 13;
    x ^= x >> 7;
    x ^= x << 17;
    const double unit = double(x >> 11) / double(1ull << 53);
    values.push_back((unit - 0.5) * std::pow(10.0, double(int(x % 15)) - 6));
    values.push_back(std::round(unit * 1e9) / 1e9 + 5e-7);  // near a half of the last digit
  }
  for (double v : values) {
    const std::string text = formatNumber(v);
    const double c = canonical(v);
    EXPECT_EQ(c, std::strtod(text.c_str(), nullptr)) << text;
    EXPECT_FALSE(std::signbit(c) && c == 0) << text;
    EXPECT_EQ(formatNumber(c), text);
    EXPECT_EQ(canonical(c), c) << text;
  }
  EXPECT_EQ(canonical(std::nan("")), 0.0);
  EXPECT_EQ(formatNumber(1.0 / 128), "0.007812");
}

TEST(Table, CanonicalisedTableIsItsTextReadBack) {
  Table t = sample();
  t.fps = 24.0000004;
  t.rows[0].position = {1.0 / 3, -0.0000001, 2.0 / 3};
  t.rows[0].pose = "";
  t.models.lights[0].direction = {0.3, -0.7, 0.1};  // aimed by heading: not written
  canonicalise(t);
  ReadError err;
  auto back = read(write(t), err);
  ASSERT_TRUE(back) << err.line << ": " << err.message;
  EXPECT_TRUE(*back == t);
  EXPECT_EQ(write(*back), write(t));
  EXPECT_EQ(t.rows[0].position[1], 0.0);
  EXPECT_FALSE(std::signbit(t.rows[0].position[1]));
}

}  // namespace
}  // namespace ctl::table
