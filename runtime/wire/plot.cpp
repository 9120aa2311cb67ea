#include "runtime/wire/plot.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace ctl::runtime {
namespace {

struct ParamInfo {
  PlotParam param;
  const char* name;     // on the command line
  const char* title;    // "<title> against time"
  const char* axis;     // the y axis title, with its unit
  const char* meaning;  // the subtitle's explanation
  bool fromZero;        // the y axis always shows 0
};

const std::array<ParamInfo, 11> kParams = {{
    {PlotParam::Distance, "distance", "Distance travelled", "distance (set units)",
     "ground (xz) distance, summed frame to frame from each object's first frame", true},
    {PlotParam::Speed, "speed", "Speed", "speed (set units per frame)",
     "ground (xz) distance covered since the previous frame", true},
    {PlotParam::Height, "height", "Height", "height y (set units)", "location y, up", false},
    {PlotParam::Heading, "heading", "Heading", "heading (degrees)",
     "0 = +z, positive clockwise seen from above; continuous through \u00b1180", false},
    {PlotParam::Tilt, "tilt", "Tilt", "tilt (degrees)", "0 = parallel to the ground, positive up",
     false},
    {PlotParam::Zoom, "zoom", "Zoom", "lens angle (degrees)", "camera lens (view) angle", false},
    {PlotParam::Screen, "screen", "Screen rotation", "screen rotation (degrees)",
     "rotation of the camera's image plane", false},
    {PlotParam::Intensity, "intensity", "Light intensity", "intensity (0 to 1)",
     "light intensity, 0 = off, 1 = full", true},
    {PlotParam::X, "x", "Location x", "x (set units)", "location x on the ground plane", false},
    {PlotParam::Z, "z", "Location z", "z (set units)", "location z on the ground plane", false},
    {PlotParam::Scale, "scale", "Scale", "scale (times model size)", "uniform scale of the model",
     false},
}};

const ParamInfo& info(PlotParam p) {
  for (const auto& i : kParams)
    if (i.param == p) return i;
  return kParams[0];
}

// SPEC §3: red cameras, green cast, blue lights; shades and dashes tell several apart.
const std::array<const char*, 4>& shades(table::ObjectKind k) {
  static const std::array<const char*, 4> red = {"#d62728", "#8c1010", "#e6550d", "#c51b7d"};
  static const std::array<const char*, 4> green = {"#2ca02c", "#0b5d1e", "#66a61e", "#1b9e77"};
  static const std::array<const char*, 4> blue = {"#1f77b4", "#08306b", "#4292c6", "#5e3c99"};
  switch (k) {
    case table::ObjectKind::Camera:
      return red;
    case table::ObjectKind::Cast:
      return green;
    case table::ObjectKind::Light:
      return blue;
  }
  return green;
}
const std::array<const char*, 4> kDashes = {"", "9 4", "2 3", "10 3 2 3"};

// The n-th object of a kind: shade n mod 4, and a dash that shifts every four, so the
// first sixteen of a kind all differ.
void styleOf(table::ObjectKind k, size_t n, std::string& colour, std::string& dash) {
  colour = shades(k)[n % 4];
  dash = kDashes[(n + n / 4) % 4];
}

// Which kinds a parameter means something for; others carry the table's filler value.
const char* onlyFor(PlotParam p, table::ObjectKind k) {
  switch (p) {
    case PlotParam::Zoom:
    case PlotParam::Screen:
      return k == table::ObjectKind::Camera ? nullptr : "cameras";
    case PlotParam::Intensity:
      return k == table::ObjectKind::Light ? nullptr : "lights";
    case PlotParam::Scale:
      return k == table::ObjectKind::Cast ? nullptr : "cast members";
    default:
      return nullptr;
  }
}

// Legend names longer than this are cut (with an ellipsis) to fit the legend's width.
constexpr size_t kLegendName = 14;

std::string num(double v) {
  std::string s = fmt::format("{:.2f}", v);
  if (s == "-0.00") s = "0.00";
  return s;
}

std::string escape(std::string_view s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string fpsText(double fps) {
  std::string s = fmt::format("{:.3f}", fps);
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  return s;
}

}  // namespace

std::string_view plotParamName(PlotParam p) {
  return info(p).name;
}

std::optional<PlotParam> plotParamFromName(std::string_view name) {
  for (const auto& i : kParams)
    if (name == i.name) return i.param;
  return std::nullopt;
}

const std::vector<std::string>& plotParamNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& i : kParams) n.emplace_back(i.name);
    return n;
  }();
  return names;
}

std::string tickLabel(double v, int decimals) {
  std::string s = fmt::format("{:.{}f}", v, std::max(0, decimals));
  if (s.front() == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  return s;
}

Ticks niceTicks(double lo, double hi, int maxIntervals, double minStep) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) {
    lo = 0;
    hi = 1;
  }
  if (lo > hi) std::swap(lo, hi);
  if (hi - lo <= 1e-12 * std::max(1.0, std::abs(lo))) {
    const double v = lo, pad = v == 0 ? 1.0 : std::abs(v) * 0.1;
    lo = v - pad;
    hi = v + pad;
  }
  maxIntervals = std::max(1, maxIntervals);
  const double eps = 1e-9;
  int e = int(std::floor(std::log10((hi - lo) / maxIntervals)));
  Ticks t;
  for (;; ++e) {
    const double mag = std::pow(10.0, e);
    bool found = false;
    for (int m : {1, 2, 5}) {
      const double step = m * mag;
      if (step < minStep * (1 - eps)) continue;
      const double k0 = std::floor(lo / step + eps), k1 = std::ceil(hi / step - eps);
      if (k1 - k0 > maxIntervals) continue;
      // k·m·10^e computed so that 0.3 is 0.3, not 0.30000000000000004.
      auto at = [&](double k) {
        double v = e < 0 ? (k * m) / std::pow(10.0, -e) : k * m * mag;
        return v + 0.0;  // no -0
      };
      t.step = step;
      t.decimals = std::max(0, -e);
      for (double k = k0; k <= k1; ++k) t.values.push_back(at(k));
      t.lo = t.values.front();
      t.hi = t.values.back();
      found = true;
      break;
    }
    if (found) break;
  }
  return t;
}

std::vector<PlotPoint> parameterSeries(const table::Table& t, int objectCode, PlotParam p) {
  std::vector<const table::Row*> rows;
  for (const auto& r : t.rows)
    if (r.object == objectCode) rows.push_back(&r);
  std::stable_sort(rows.begin(), rows.end(),
                   [](const table::Row* a, const table::Row* b) { return a->frame < b->frame; });
  std::vector<PlotPoint> out;
  out.reserve(rows.size());
  double distance = 0, heading = 0;
  for (size_t i = 0; i < rows.size(); ++i) {
    const table::Row& r = *rows[i];
    double step = 0;
    int gap = 1;
    if (i > 0) {
      const table::Row& q = *rows[i - 1];
      step = std::hypot(r.position[0] - q.position[0], r.position[2] - q.position[2]);
      gap = std::max(1, r.frame - q.frame);
    }
    double v = 0;
    switch (p) {
      case PlotParam::Distance:
        v = distance += step;
        break;
      case PlotParam::Speed:
        v = step / gap;
        break;
      case PlotParam::Height:
        v = r.position[1];
        break;
      case PlotParam::Heading:
        // The table's heading plus the whole turns that keep it within 180° of the last.
        heading =
            i == 0 ? r.heading : r.heading + 360.0 * std::round((heading - r.heading) / 360.0);
        v = heading;
        break;
      case PlotParam::Tilt:
        v = r.tilt;
        break;
      case PlotParam::Zoom:
        v = r.zoom;
        break;
      case PlotParam::Screen:
        v = r.screen;
        break;
      case PlotParam::Intensity:
        v = r.intensity;
        break;
      case PlotParam::X:
        v = r.position[0];
        break;
      case PlotParam::Z:
        v = r.position[2];
        break;
      case PlotParam::Scale:
        v = r.scale;
        break;
    }
    out.push_back({r.frame, v});
  }
  return out;
}

std::optional<Plot> layoutPlot(const table::Table& t, const PlotRequest& r, PlotError& error) {
  auto fail = [&](PlotError::Code c, std::string msg, std::string subject = "") {
    error = {c, std::move(msg), std::move(subject)};
    return std::nullopt;
  };
  std::vector<const table::ObjectInfo*> objects;
  for (const auto& name : r.objects) {
    auto it = std::find_if(t.objects.begin(), t.objects.end(),
                           [&](const table::ObjectInfo& o) { return o.name == name; });
    if (it == t.objects.end())
      return fail(PlotError::Code::UnknownObject, fmt::format("no object named '{}'", name), name);
    if (std::find(objects.begin(), objects.end(), &*it) == objects.end()) objects.push_back(&*it);
  }
  if (objects.empty()) return fail(PlotError::Code::NoObjects, "no object to plot");

  const int first = r.first.value_or(t.firstFrame), last = r.last.value_or(t.lastFrame);
  if (first > last)
    return fail(
        PlotError::Code::EmptyRange,
        fmt::format("the frame range {}-{} is empty: it ends before it starts", first, last));
  const int lo = std::max(first, t.firstFrame), hi = std::min(last, t.lastFrame);
  if (lo > hi)
    return fail(PlotError::Code::EmptyRange,
                fmt::format("frames {}-{} are outside the scene's frames {}-{}", first, last,
                            t.firstFrame, t.lastFrame));

  const ParamInfo& pi = info(r.param);
  Plot p;
  p.width = r.width;
  p.height = r.height;
  p.first = lo;
  p.last = hi;
  p.markers = hi - lo + 1 <= 60;

  std::array<size_t, 3> perKind{0, 0, 0};
  double vmin = INFINITY, vmax = -INFINITY;
  for (const auto* o : objects) {
    Series s;
    s.name = o->name;
    s.kind = o->kind;
    styleOf(o->kind, perKind[size_t(o->kind)]++, s.colour, s.dash);
    for (const PlotPoint& q : parameterSeries(t, o->code, r.param)) {
      if (q.frame < lo || q.frame > hi || !std::isfinite(q.value)) continue;
      if (!r.frames.empty() && !std::binary_search(r.frames.begin(), r.frames.end(), q.frame))
        continue;
      s.points.push_back(q);
      vmin = std::min(vmin, q.value);
      vmax = std::max(vmax, q.value);
    }
    if (const char* who = onlyFor(r.param, o->kind))
      p.warnings.push_back(
          fmt::format("'{}' applies to {} only; {} is a {} (drawn at its table value)", pi.name,
                      who, o->name, table::kindNoun(o->kind)));
    p.series.push_back(std::move(s));
  }
  if (!(vmin <= vmax))
    return fail(PlotError::Code::EmptyRange,
                fmt::format("the table has no rows for these objects in frames {}-{}", lo, hi));
  if (pi.fromZero) {
    vmin = std::min(vmin, 0.0);
    if (vmax <= 0 && vmin == 0) vmax = 1;
  }
  if (r.param == PlotParam::Intensity) vmax = std::max(vmax, 1.0);
  p.x = niceTicks(lo, hi, 10, 1);
  p.y = niceTicks(vmin, vmax, 8);

  std::string names;
  for (const auto& s : p.series) names += (names.empty() ? "" : ", ") + s.name;
  p.title = fmt::format("{} against time", pi.title);
  std::string scene = t.title.empty()
                          ? fmt::format("Scene {}", t.sceneNumber)
                          : fmt::format("Scene {} \u201c{}\u201d", t.sceneNumber, t.title);
  p.subtitle = fmt::format("{}, frames {}\u2013{}", scene, lo, hi);
  p.caption = pi.meaning;
  p.xTitle = fmt::format("time (frames, {} per second)", fpsText(t.fps));
  p.yTitle = pi.axis;

  // Room for the y labels on the left, the legend on the right.
  size_t label = 0;
  for (double v : p.y.values) label = std::max(label, tickLabel(v, p.y.decimals).size());
  const double left = 46 + 7.0 * double(label), right = 190, top = 76, bottom = 58;
  p.area = {left, top, std::max(50.0, p.width - left - right),
            std::max(50.0, p.height - top - bottom)};
  return p;
}

SvgPoint toSvg(const Plot& p, double frame, double value) {
  const double fx = (frame - p.x.lo) / (p.x.hi - p.x.lo);
  const double fy = (value - p.y.lo) / (p.y.hi - p.y.lo);
  return {p.area.left + fx * p.area.width, p.area.top + (1 - fy) * p.area.height};
}

std::string renderSvg(const Plot& p) {
  const Box& a = p.area;
  const double right = a.left + a.width, bottom = a.top + a.height;
  std::string o;
  o += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  o += fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} "
      "{1}\" "
      "font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\" font-size=\"12\" "
      "fill=\"#222222\">\n",
      p.width, p.height);
  std::string names;
  for (const auto& s : p.series) names += (names.empty() ? "" : ", ") + s.name;
  o += fmt::format("<title>{}: {}</title>\n", escape(p.title), escape(names));
  o += fmt::format("<rect width=\"{}\" height=\"{}\" fill=\"#ffffff\"/>\n", p.width, p.height);
  const double mid = a.left + a.width / 2;
  o += fmt::format(
      "<text x=\"{}\" y=\"{}\" text-anchor=\"middle\" font-size=\"17\" "
      "font-weight=\"bold\">{}</text>\n",
      num(mid), num(26), escape(p.title));
  o += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"middle\" fill=\"#444444\">{}</text>\n",
                   num(mid), num(45), escape(p.subtitle));
  o += fmt::format(
      "<text x=\"{}\" y=\"{}\" text-anchor=\"middle\" font-size=\"11\" font-style=\"italic\" "
      "fill=\"#666666\">{}</text>\n",
      num(mid), num(61), escape(p.caption));

  // Grid lines at the inner ticks.
  o += "<g id=\"grid\" stroke=\"#e6e6e6\" stroke-width=\"1\">\n";
  for (size_t i = 1; i + 1 < p.x.values.size(); ++i) {
    const double x = toSvg(p, p.x.values[i], p.y.lo).x;
    o += fmt::format("<line x1=\"{0}\" y1=\"{1}\" x2=\"{0}\" y2=\"{2}\"/>\n", num(x), num(a.top),
                     num(bottom));
  }
  for (size_t i = 1; i + 1 < p.y.values.size(); ++i) {
    const double y = toSvg(p, p.x.lo, p.y.values[i]).y;
    o += fmt::format("<line x1=\"{1}\" y1=\"{0}\" x2=\"{2}\" y2=\"{0}\"/>\n", num(y), num(a.left),
                     num(right));
  }
  o += "</g>\n";

  // Axes: tick marks, labels, titles.
  o += "<g id=\"x-axis\">\n";
  for (double v : p.x.values) {
    const double x = toSvg(p, v, p.y.lo).x;
    o += fmt::format("<line x1=\"{0}\" y1=\"{1}\" x2=\"{0}\" y2=\"{2}\" stroke=\"#333333\"/>\n",
                     num(x), num(bottom), num(bottom + 5));
    o += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">{}</text>\n", num(x),
                     num(bottom + 19), tickLabel(v, p.x.decimals));
  }
  o += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"middle\" font-size=\"13\">{}</text>\n",
                   num(mid), num(bottom + 42), escape(p.xTitle));
  o += "</g>\n";
  o += "<g id=\"y-axis\">\n";
  for (double v : p.y.values) {
    const double y = toSvg(p, p.x.lo, v).y;
    o += fmt::format("<line x1=\"{1}\" y1=\"{0}\" x2=\"{2}\" y2=\"{0}\" stroke=\"#333333\"/>\n",
                     num(y), num(a.left - 5), num(a.left));
    o += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"end\">{}</text>\n", num(a.left - 8),
                     num(y + 4), tickLabel(v, p.y.decimals));
  }
  const double ty = a.top + a.height / 2;
  o += fmt::format(
      "<text x=\"{0}\" y=\"{1}\" transform=\"rotate(-90 {0} {1})\" text-anchor=\"middle\" "
      "font-size=\"13\" dominant-baseline=\"middle\">{2}</text>\n",
      num(18), num(ty), escape(p.yTitle));
  o += "</g>\n";
  o += fmt::format(
      "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"#333333\"/>\n",
      num(a.left), num(a.top), num(a.width), num(a.height));

  // The curves: one polyline per run of consecutive frames.
  o += "<g id=\"series\" fill=\"none\" stroke-width=\"2\" stroke-linejoin=\"round\" "
       "stroke-linecap=\"round\">\n";
  for (size_t i = 0; i < p.series.size(); ++i) {
    const Series& s = p.series[i];
    o += fmt::format("<g id=\"series-{}\" data-object=\"{}\" stroke=\"{}\"", i + 1, escape(s.name),
                     s.colour);
    if (!s.dash.empty()) o += fmt::format(" stroke-dasharray=\"{}\"", s.dash);
    o += ">\n";
    for (size_t k = 0; k < s.points.size();) {
      size_t end = k + 1;
      while (end < s.points.size() && s.points[end].frame == s.points[end - 1].frame + 1) ++end;
      o += "<polyline points=\"";
      for (size_t j = k; j < end; ++j) {
        const SvgPoint q = toSvg(p, s.points[j].frame, s.points[j].value);
        o += fmt::format("{}{},{}", j == k ? "" : " ", num(q.x), num(q.y));
      }
      o += "\"/>\n";
      k = end;
    }
    if (p.markers) {
      o += fmt::format("<g fill=\"{}\" stroke=\"none\">\n", s.colour);
      for (const auto& pt : s.points) {
        const SvgPoint q = toSvg(p, pt.frame, pt.value);
        o += fmt::format("<circle cx=\"{}\" cy=\"{}\" r=\"2.5\"/>\n", num(q.x), num(q.y));
      }
      o += "</g>\n";
    }
    o += "</g>\n";
  }
  o += "</g>\n";

  // The legend, beside the plot so that it never hides a curve.
  const double lx = right + 16, ly = a.top;
  const double lw = std::max(60.0, p.width - lx - 10), lh = 14 + 22.0 * double(p.series.size());
  o += "<g id=\"legend\">\n";
  o += fmt::format(
      "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"#ffffff\" stroke=\"#cccccc\"/>\n",
      num(lx), num(ly), num(lw), num(lh));
  for (size_t i = 0; i < p.series.size(); ++i) {
    const Series& s = p.series[i];
    const double y = ly + 18 + 22.0 * double(i);
    o += fmt::format(
        "<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"{}\" stroke-width=\"2\"",
        num(lx + 10), num(y), num(lx + 40), num(y), s.colour);
    if (!s.dash.empty()) o += fmt::format(" stroke-dasharray=\"{}\"", s.dash);
    o += "/>\n";
    if (p.markers)
      o += fmt::format("<circle cx=\"{}\" cy=\"{}\" r=\"2.5\" fill=\"{}\"/>\n", num(lx + 25),
                       num(y), s.colour);
    // A long name is cut to fit beside the graph; the whole name is its tooltip.
    const bool cut = s.name.size() > kLegendName;
    const std::string shown = cut ? s.name.substr(0, kLegendName - 1) + "\u2026" : s.name;
    o += fmt::format("<text x=\"{}\" y=\"{}\">{}{} <tspan fill=\"#777777\">{}</tspan></text>\n",
                     num(lx + 48), num(y + 4),
                     cut ? fmt::format("<title>{}</title>", escape(s.name)) : "", escape(shown),
                     table::kindName(s.kind));
  }
  o += "</g>\n";
  o += "</svg>\n";
  return o;
}

std::optional<std::string> plotSvg(const table::Table& t, const PlotRequest& r, PlotError& error) {
  auto p = layoutPlot(t, r, error);
  if (!p) return std::nullopt;
  return renderSvg(*p);
}

}  // namespace ctl::runtime
