#include "runtime/wire/plot.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <regex>

namespace ctl::runtime {
namespace {

// A table of objects over frames first..last; `at(code, frame)` fills each row.
template <class F>
table::Table makeTable(std::vector<table::ObjectInfo> objects, int first, int last, F at) {
  table::Table t;
  t.title = "test";
  t.sceneNumber = 4;
  t.firstFrame = first;
  t.lastFrame = last;
  t.objects = std::move(objects);
  for (int f = first; f <= last; ++f)
    for (const auto& o : t.objects) {
      table::Row r;
      r.frame = f;
      r.object = o.code;
      at(o.code, f, r);
      t.rows.push_back(r);
    }
  return t;
}

std::vector<double> values(const std::vector<PlotPoint>& pts) {
  std::vector<double> v;
  for (const auto& p : pts) v.push_back(p.value);
  return v;
}

// The `points` attribute of every polyline in document order.
std::vector<std::string> polylines(const std::string& svg) {
  std::vector<std::string> out;
  std::regex re("<polyline points=\"([^\"]*)\"");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), re); it != std::sregex_iterator();
       ++it)
    out.push_back((*it)[1]);
  return out;
}

TEST(NiceTicks, StepsOfOneTwoFive) {
  Ticks t = niceTicks(0, 26.5);
  EXPECT_EQ(t.step, 5);
  EXPECT_EQ(t.lo, 0);
  EXPECT_EQ(t.hi, 30);
  EXPECT_EQ(t.decimals, 0);
  EXPECT_EQ(t.values, (std::vector<double>{0, 5, 10, 15, 20, 25, 30}));

  t = niceTicks(1, 90, 10, 1);
  EXPECT_EQ(t.step, 10);
  EXPECT_EQ(t.lo, 0);
  EXPECT_EQ(t.hi, 90);

  t = niceTicks(0, 0.387);
  EXPECT_DOUBLE_EQ(t.step, 0.05);
  EXPECT_EQ(t.decimals, 2);
  EXPECT_EQ(t.values.back(), 0.4);

  t = niceTicks(-7, 3);
  EXPECT_EQ(t.step, 2);
  EXPECT_EQ(t.lo, -8);
  EXPECT_EQ(t.hi, 4);

  t = niceTicks(0, 14000);
  EXPECT_EQ(t.step, 2000);
}

TEST(NiceTicks, ValuesAreExactDecimals) {
  Ticks t = niceTicks(0, 0.7);
  EXPECT_DOUBLE_EQ(t.step, 0.1);
  ASSERT_GE(t.values.size(), 4u);
  EXPECT_EQ(t.values[3], 0.3);  // not 0.30000000000000004
  for (double v : t.values) EXPECT_FALSE(std::signbit(v)) << v;
}

TEST(NiceTicks, MinimumStepAndAtMostMaxIntervals) {
  Ticks t = niceTicks(1, 3, 10, 1);
  EXPECT_EQ(t.step, 1);  // frames: never half a frame
  EXPECT_EQ(t.values, (std::vector<double>{1, 2, 3}));
  for (double hi : {1.0, 7.3, 19.0, 101.0, 999.0, 12345.0}) {
    Ticks u = niceTicks(0, hi, 6);
    EXPECT_LE(u.values.size(), 7u) << hi;
    EXPECT_LE(u.lo, 0) << hi;
    EXPECT_GE(u.hi, hi) << hi;
    const double m = u.step / std::pow(10.0, std::floor(std::log10(u.step) + 1e-9));
    EXPECT_TRUE(std::abs(m - 1) < 1e-9 || std::abs(m - 2) < 1e-9 || std::abs(m - 5) < 1e-9)
        << u.step;
  }
}

TEST(NiceTicks, EmptyRangeIsWidened) {
  Ticks t = niceTicks(40, 40);
  EXPECT_LT(t.lo, 40);
  EXPECT_GT(t.hi, 40);
  t = niceTicks(0, 0);
  EXPECT_EQ(t.lo, -1);
  EXPECT_EQ(t.hi, 1);
}

TEST(TickLabel, FixedAndNeverMinusZero) {
  EXPECT_EQ(tickLabel(0.25, 2), "0.25");
  EXPECT_EQ(tickLabel(10, 0), "10");
  EXPECT_EQ(tickLabel(-0.0, 1), "0.0");
  EXPECT_EQ(tickLabel(-0.0001, 2), "0.00");
  EXPECT_EQ(tickLabel(-5, 0), "-5");
}

TEST(PlotParams, NamesRoundTrip) {
  for (const auto& n : plotParamNames()) {
    auto p = plotParamFromName(n);
    ASSERT_TRUE(p) << n;
    EXPECT_EQ(plotParamName(*p), n);
  }
  EXPECT_FALSE(plotParamFromName("hieght"));
}

TEST(ParameterSeries, DistanceSumsGroundStepsAndSpeedIsTheStep) {
  // (0,0) -> (3,4) -> (3,4) -> (6,8): steps 5, 0, 5; y changes are not ground distance.
  const double xs[] = {0, 3, 3, 6}, zs[] = {0, 4, 4, 8};
  auto t = makeTable({{1, table::ObjectKind::Cast, "ball", "ball"}}, 1, 4,
                     [&](int, int f, table::Row& r) {
                       r.position = {xs[f - 1], double(f) * 10, zs[f - 1]};
                     });
  EXPECT_EQ(values(parameterSeries(t, 1, PlotParam::Distance)), (std::vector<double>{0, 5, 5, 10}));
  EXPECT_EQ(values(parameterSeries(t, 1, PlotParam::Speed)), (std::vector<double>{0, 5, 0, 5}));
  EXPECT_EQ(values(parameterSeries(t, 1, PlotParam::Height)),
            (std::vector<double>{10, 20, 30, 40}));
  EXPECT_EQ(values(parameterSeries(t, 1, PlotParam::X)), (std::vector<double>{0, 3, 3, 6}));
}

TEST(ParameterSeries, DistanceCountsFromTheObjectsFirstFrameNotTheRange) {
  auto t = makeTable({{1, table::ObjectKind::Cast, "ball", "ball"}}, 1, 10,
                     [](int, int f, table::Row& r) {
                       r.position = {double(f - 1), 0, 0};
                     });
  PlotRequest req;
  req.objects = {"ball"};
  req.first = 5;
  req.last = 8;
  PlotError err;
  auto p = layoutPlot(t, req, err);
  ASSERT_TRUE(p) << err.message;
  ASSERT_EQ(p->series.size(), 1u);
  EXPECT_EQ(values(p->series[0].points), (std::vector<double>{4, 5, 6, 7}));
  EXPECT_EQ(p->series[0].points.front().frame, 5);
}

TEST(ParameterSeries, HeadingIsContinuousThroughTheHalfTurn) {
  const double hs[] = {170, -170, -150, 170, 10};
  auto t = makeTable({{1, table::ObjectKind::Camera, "cam", "-"}}, 1, 5,
                     [&](int, int f, table::Row& r) { r.heading = hs[f - 1]; });
  EXPECT_EQ(values(parameterSeries(t, 1, PlotParam::Heading)),
            (std::vector<double>{170, 190, 210, 170, 10}));
}

// One cast member walking 1 unit a frame along x over frames 1..5: distance 0..4.
table::Table walker() {
  return makeTable({{1, table::ObjectKind::Cast, "walker", "ball"}}, 1, 5,
                   [](int, int f, table::Row& r) {
                     r.position = {double(f - 1), 0, 0};
                   });
}

TEST(Layout, PolylinePointsLandOnTheAxes) {
  PlotRequest req;
  req.objects = {"walker"};
  PlotError err;
  auto p = layoutPlot(walker(), req, err);
  ASSERT_TRUE(p) << err.message;
  EXPECT_EQ(p->x.lo, 1);
  EXPECT_EQ(p->x.hi, 5);
  EXPECT_EQ(p->y.lo, 0);
  EXPECT_EQ(p->y.hi, 4);
  const Box& a = p->area;
  // Frame 1 at distance 0 is the bottom-left corner, frame 5 at 4 the top-right, frame 3
  // at 2 the centre; frames 2 and 4 a quarter of the way in.
  std::vector<std::pair<double, double>> want = {{a.left, a.top + a.height},
                                                 {a.left + a.width / 4, a.top + a.height * 3 / 4},
                                                 {a.left + a.width / 2, a.top + a.height / 2},
                                                 {a.left + a.width * 3 / 4, a.top + a.height / 4},
                                                 {a.left + a.width, a.top}};
  std::string expected;
  for (const auto& [x, y] : want)
    expected += fmt::format("{}{:.2f},{:.2f}", expected.empty() ? "" : " ", x, y);
  auto lines = polylines(renderSvg(*p));
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0], expected);
  SvgPoint c = toSvg(*p, 3, 2);
  EXPECT_DOUBLE_EQ(c.x, a.left + a.width / 2);
  EXPECT_DOUBLE_EQ(c.y, a.top + a.height / 2);
}

TEST(Layout, AMissingFrameBreaksTheLine) {
  auto t = walker();
  t.rows.erase(t.rows.begin() + 2);  // frame 3
  PlotRequest req;
  req.objects = {"walker"};
  PlotError err;
  auto svg = plotSvg(t, req, err);
  ASSERT_TRUE(svg) << err.message;
  auto lines = polylines(*svg);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(std::count(lines[0].begin(), lines[0].end(), ','), 2);
  EXPECT_EQ(std::count(lines[1].begin(), lines[1].end(), ','), 2);
}

table::Table studio() {
  return makeTable({{1, table::ObjectKind::Cast, "chief", "robot"},
                    {2, table::ObjectKind::Cast, "blue", "robot"},
                    {3, table::ObjectKind::Camera, "main", "-"},
                    {4, table::ObjectKind::Light, "key", "-"}},
                   1, 20, [](int code, int f, table::Row& r) {
                     r.position = {double(code * f), 1, 0};
                     r.zoom = code == 3 ? 45 : 0;
                   });
}

TEST(Layout, LegendListsEveryObjectInOrderWithItsKindColour) {
  PlotRequest req;
  req.objects = {"main", "chief", "key", "blue"};
  PlotError err;
  auto p = layoutPlot(studio(), req, err);
  ASSERT_TRUE(p) << err.message;
  ASSERT_EQ(p->series.size(), 4u);
  EXPECT_EQ(p->series[0].colour, "#d62728");  // camera: red
  EXPECT_EQ(p->series[1].colour, "#2ca02c");  // first cast member: green, solid
  EXPECT_EQ(p->series[1].dash, "");
  EXPECT_EQ(p->series[2].colour, "#1f77b4");  // light: blue
  EXPECT_EQ(p->series[3].colour, "#0b5d1e");  // second cast member: another green, dashed
  EXPECT_NE(p->series[3].dash, "");

  const std::string svg = renderSvg(*p);
  const size_t legend = svg.find("<g id=\"legend\">");
  ASSERT_NE(legend, std::string::npos);
  std::regex entry(
      "<text x=\"[0-9.]+\" y=\"[0-9.]+\">([a-z]+) <tspan fill=\"#777777\">([a-z]+)</tspan>");
  std::vector<std::string> got;
  std::string rest = svg.substr(legend);
  for (auto it = std::sregex_iterator(rest.begin(), rest.end(), entry);
       it != std::sregex_iterator(); ++it)
    got.push_back((*it)[1].str() + " " + (*it)[2].str());
  EXPECT_EQ(got, (std::vector<std::string>{"main camera", "chief cast", "key light", "blue cast"}));
}

TEST(Layout, TitlesNameTheParameterAndItsUnits) {
  PlotRequest req;
  req.objects = {"chief"};
  PlotError err;
  auto p = layoutPlot(studio(), req, err);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->title, "Distance travelled against time");
  EXPECT_EQ(p->yTitle, "distance (set units)");
  EXPECT_EQ(p->xTitle, "time (frames, 25 per second)");
  EXPECT_NE(p->subtitle.find("frames 1"), std::string::npos);
  req.param = PlotParam::Heading;
  p = layoutPlot(studio(), req, err);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->yTitle, "heading (degrees)");
}

TEST(Layout, CameraParameterOfACastMemberIsAWarning) {
  PlotRequest req;
  req.objects = {"chief", "main"};
  req.param = PlotParam::Zoom;
  PlotError err;
  auto p = layoutPlot(studio(), req, err);
  ASSERT_TRUE(p);
  ASSERT_EQ(p->warnings.size(), 1u);
  EXPECT_NE(p->warnings[0].find("chief is a cast member"), std::string::npos);
}

TEST(Layout, Errors) {
  PlotError err;
  PlotRequest req;
  req.objects = {"chef"};
  EXPECT_FALSE(layoutPlot(studio(), req, err));
  EXPECT_EQ(err.code, PlotError::Code::UnknownObject);
  EXPECT_EQ(err.subject, "chef");

  req.objects = {};
  EXPECT_FALSE(layoutPlot(studio(), req, err));
  EXPECT_EQ(err.code, PlotError::Code::NoObjects);

  req.objects = {"chief"};
  req.first = 10;
  req.last = 5;
  EXPECT_FALSE(layoutPlot(studio(), req, err));
  EXPECT_EQ(err.code, PlotError::Code::EmptyRange);

  req.first = 30;
  req.last = 40;
  EXPECT_FALSE(layoutPlot(studio(), req, err));
  EXPECT_EQ(err.code, PlotError::Code::EmptyRange);
  EXPECT_NE(err.message.find("1-20"), std::string::npos);

  req.first = -5;  // clipped to the scene
  req.last = 3;
  auto p = layoutPlot(studio(), req, err);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->first, 1);
  EXPECT_EQ(p->last, 3);
}

TEST(Layout, DuplicateObjectsAreDrawnOnce) {
  PlotRequest req;
  req.objects = {"chief", "blue", "chief"};
  PlotError err;
  auto p = layoutPlot(studio(), req, err);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->series.size(), 2u);
}

TEST(Svg, DeterministicWithFixedNumberFormat) {
  PlotRequest req;
  req.objects = {"chief", "blue", "main", "key"};
  PlotError err;
  auto a = plotSvg(studio(), req, err), b = plotSvg(studio(), req, err);
  ASSERT_TRUE(a && b);
  EXPECT_EQ(*a, *b);
  EXPECT_EQ(a->find("-0.00"), std::string::npos);
  EXPECT_EQ(a->rfind("<?xml", 0), 0u);
  EXPECT_EQ(a->substr(a->size() - 7), "</svg>\n");
  // Every coordinate has exactly two decimals.
  std::regex coord(" (?:x|y|x1|y1|x2|y2|cx|cy)=\"([^\"]*)\"");
  for (auto it = std::sregex_iterator(a->begin(), a->end(), coord); it != std::sregex_iterator();
       ++it)
    EXPECT_TRUE(std::regex_match((*it)[1].str(), std::regex("-?[0-9]+\\.[0-9]{2}"))) << (*it)[0];
}

TEST(Svg, LongNamesAreCutInTheLegendWithATooltip) {
  auto t = walker();
  t.objects[0].name = "a_very_long_object_name";
  PlotRequest req;
  req.objects = {"a_very_long_object_name"};
  PlotError err;
  auto svg = plotSvg(t, req, err);
  ASSERT_TRUE(svg);
  EXPECT_NE(svg->find("<title>a_very_long_object_name</title>a_very_long_o\u2026 <tspan"),
            std::string::npos);
}

TEST(Svg, NamesAreEscaped) {
  auto t = walker();
  t.title = "a <b> & \"c\"";
  PlotRequest req;
  req.objects = {"walker"};
  PlotError err;
  auto svg = plotSvg(t, req, err);
  ASSERT_TRUE(svg);
  EXPECT_EQ(svg->find("<b>"), std::string::npos);
  EXPECT_NE(svg->find("a &lt;b&gt; &amp; &quot;c&quot;"), std::string::npos);
}

}  // namespace
}  // namespace ctl::runtime
