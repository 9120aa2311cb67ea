// Motion graphs (§4.3, SPEC §9; the thesis' Figs 3.7, 3.9, 3.11, 3.12, 3.15): a
// parameter of one or more objects against time, drawn from the animation table as
// plain SVG text. Pure: a table and a request in, a Plot (the laid-out graph, for tests
// and other renderers) or SVG text out, the same bytes for the same input.
//
// Colours follow the object kinds (SPEC §3): red cameras, green cast, blue lights;
// several objects of one kind get different shades and dash patterns.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "table/table.h"

namespace ctl::runtime {

enum class PlotParam {
  Distance,  // cumulative ground (xz) distance from the object's first frame
  Speed,     // ground distance covered since the previous frame
  Height,    // y
  Heading,   // unwrapped: continuous through ±180°
  Tilt,
  Zoom,
  Screen,
  Intensity,
  X,
  Z,
  Scale,
};

// Names as typed on the command line: distance, speed, height, heading, …
std::string_view plotParamName(PlotParam p);
std::optional<PlotParam> plotParamFromName(std::string_view name);
const std::vector<std::string>& plotParamNames();

// Axis ticks at "nice" values: steps of 1, 2 or 5 times a power of ten, at least
// `minStep`, with at most `maxIntervals` intervals. The axis runs from the multiple of
// the step at or below `lo` to the one at or above `hi`; an empty range (hi <= lo) is
// widened around its value first.
struct Ticks {
  double lo = 0, hi = 1;  // the axis ends
  double step = 1;
  int decimals = 0;            // digits after the point that every label needs
  std::vector<double> values;  // lo, lo + step, …, hi
};
Ticks niceTicks(double lo, double hi, int maxIntervals = 8, double minStep = 0);
// A tick value as its label: fixed, `decimals` digits, never "-0".
std::string tickLabel(double v, int decimals);

struct PlotRequest {
  std::vector<std::string> objects;  // names, in legend order; duplicates ignored
  PlotParam param = PlotParam::Distance;
  std::optional<int> first, last;  // frame range; default the table's, clipped to it
  std::vector<int> frames;         // only these frames of the range (ascending); empty: all
  int width = 800, height = 500;   // picture size, px
};

struct PlotPoint {
  int frame = 0;
  double value = 0;
};

struct Series {
  std::string name;
  table::ObjectKind kind = table::ObjectKind::Cast;
  std::string colour;             // #rrggbb
  std::string dash;               // SVG stroke-dasharray; empty = solid
  std::vector<PlotPoint> points;  // ascending frames, within the range
};

struct Box {
  double left = 0, top = 0, width = 0, height = 0;
};

// A laid-out graph: everything renderSvg draws.
struct Plot {
  int width = 800, height = 500;
  std::string title;
  std::string subtitle;  // the scene and the frames shown
  std::string caption;   // what the parameter means
  std::string xTitle, yTitle;
  Box area;  // the plotting area, px; x grows right, y grows down
  Ticks x, y;
  int first = 0, last = 0;  // the frames shown
  bool markers = false;     // a dot at every frame location (short ranges)
  std::vector<Series> series;
  std::vector<std::string> warnings;  // e.g. a camera-only parameter asked of a light
};

struct PlotError {
  enum class Code { NoObjects, UnknownObject, EmptyRange };
  Code code = Code::NoObjects;
  std::string message;
  std::string subject;  // the unknown name, for a did-you-mean
};

// The parameter's value at each of the object's frames, in frame order (every frame the
// table has for it, not clipped).
std::vector<PlotPoint> parameterSeries(const table::Table& t, int objectCode, PlotParam p);

// Lays out the graph; on a bad request returns nothing and sets `error`.
std::optional<Plot> layoutPlot(const table::Table& t, const PlotRequest& r, PlotError& error);

// Where (frame, value) lands in the picture.
struct SvgPoint {
  double x = 0, y = 0;
};
SvgPoint toSvg(const Plot& p, double frame, double value);

std::string renderSvg(const Plot& p);

// layoutPlot then renderSvg.
std::optional<std::string> plotSvg(const table::Table& t, const PlotRequest& r, PlotError& error);

}  // namespace ctl::runtime
