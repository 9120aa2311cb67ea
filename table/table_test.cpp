#include "table/table.h"

#include <gtest/gtest.h>

namespace ctl::table {
namespace {

Table sample() {
  Table t;
  t.sceneNumber = 3;
  t.title = "the \"inspection\"";
  t.set = "studio";
  t.firstFrame = 1;
  t.lastFrame = 2;
  t.objects = {{1, Kind::Camera, "main", "-"},
               {2, Kind::Cast, "chief", "robot"},
               {3, Kind::Light, "key", "-"}};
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
  using Op = CsgToken::Op;
  // head2 * (head - head5) - rim
  robot.displays = {{"red_metal",
                     {{Op::Difference, -1},
                      {Op::Intersection, -1},
                      {Op::Leaf, 2},
                      {Op::Difference, -1},
                      {Op::Leaf, 0},
                      {Op::Leaf, 1},
                      {Op::Leaf, 3}}},
                    {"black", {{Op::Leaf, 3}}}};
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
  EXPECT_EQ(writeModels(back->models), writeModels(t.models));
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
           "\nlight 3 spot 1.000000,0.950000,0.800000 heading 20.000000\n",
           "\ncast 2 0.000000,0.500000,0.000000 red_metal=glass;black=red_metal\ncolumns ",
       })
    EXPECT_NE(text.find(line), std::string::npos) << line;
}

TEST(Table, HeaderAndRowLayout) {
  std::string text = write(sample());
  EXPECT_EQ(text.substr(0, 12), "ctl-table 1\n");
  EXPECT_NE(text.find("\nobject 2 cast chief robot\n"), std::string::npos);
  EXPECT_NE(
      text.find(
          "\n1 2 0.333333 0.000000 2.000000 0.000000 0.000000 0.000000 0.000000 0.000000 robot "
          "1.250000 0.800000 0.000000,0.600000,0.800000 0.000000 0.000000,1.000000,0.000000 0 "
          "eyes=0.500000,0.500000,0.500000\n"),
      std::string::npos);
  EXPECT_NE(
      text.find(
          "\n1 1 0.000000 3.000000 -12.000000 10.500000 -2.000000 45.000000 0.000000 0.000000 - "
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
      {good.substr(0, good.find("columns")), 0, "no 'columns' line"},
      {good + "1 2 3\n", 0, "18 columns, not 3"},
      {withLine(good, "display red_metal - head\n"), 0, "expression is malformed"},
      {withLine(good, "display red_metal head nose\n"), 0, "expression is malformed"},
      {withLine(good, "display chrome head\n"), 0, "'chrome', which is not a listed material"},
      {withLine(good, "place desk 0,0,0\n"), 0, "model 'desk', which is not listed"},
      {withLine(good, "light 2 point 1,1,1 0,-1,0 30\n"), 0, "for a light object"},
      {withLine(good, "cast 3 0,0,0 -\n"), 0, "for a cast object"},
      {withLine(good, "material m 1,1,1 1 0 0 0 0 1 \"open\n"), 0, "not closed"},
      {withLine(good, "render ray 0 4 \"x.png\"\n"), 0, "expected 'render"},
      {withLine(good, "ambient 0.1\n"), 0, "expected 'ambient R,G,B'"},
      {good + "1 9 0 0 0 0 0 0 0 0 - 1 1 0,1,0 0 0,1,0 1 -\n", 0,
       "object 9, which is not declared"},
      {good + "1 1 x 0 0 0 0 0 0 0 - 1 1 0,1,0 0 0,1,0 1 -\n", 0, "malformed number"},
      {good + "1 1 0 0 0 0 0 0 0 0 - 1 1 0,1 0 0,1,0 1 -\n", 0, "malformed number"},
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
