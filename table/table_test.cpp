#include "table/table.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <vector>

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
      {good + "1 2 3\n", 0, "18 columns, not 3"},
      {withLine(good, "display red_metal - head\n"), 0, "expression is malformed"},
      {withLine(good, "display red_metal head nose\n"), 0, "expression is malformed"},
      {withLine(good, "display chrome head\n"), 0, "'chrome', which is not a listed material"},
      {withLine(good, "place desk 0,0,0\n"), 0, "model 'desk', which is not listed"},
      {withLine(good, "light chief point 1,1,1 0,-1,0 30\n"), 0, "for a light object"},
      {withLine(good, "cast key 0,0,0 -\n"), 0, "for a cast object"},
      {withLine(good, "material m 1,1,1 1 0 0 0 0 1 \"open\n"), 0, "not closed"},
      {withLine(good, "render ray 0 4 \"x.png\"\n"), 0, "expected 'render"},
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
