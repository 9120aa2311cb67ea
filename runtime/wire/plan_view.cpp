#include "runtime/wire/plan_view.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "runtime/image/bitmap_font.h"
#include "runtime/image/image_io.h"
#include "runtime/trace/camera.h"
#include "runtime/wire/plot.h"

namespace ctl::runtime {
namespace {

// Colours are chosen as sRGB (as they look) and drawn in the image's linear RGB.
Colour srgb(float r, float g, float b) {
  return {decodeSrgb(r), decodeSrgb(g), decodeSrgb(b)};
}
Colour srgbHex(unsigned hex) {
  return srgb(float((hex >> 16) & 255) / 255.0f, float((hex >> 8) & 255) / 255.0f,
              float(hex & 255) / 255.0f);
}
Colour mix(const Colour& a, const Colour& b, float t) {
  return a + (b - a) * t;
}

const Colour kBackground = srgbHex(0x0e1216);
const Colour kGridMinor = srgbHex(0x182026);
const Colour kGridMajor = srgbHex(0x24303a);
const Colour kGridAxis = srgbHex(0x35505f);
const Colour kGridText = srgbHex(0x5a6e7c);
const Colour kUnderlay = srgbHex(0x8a8f96);
const Colour kUnused = srgbHex(0x9aa0a6);
const Colour kStrip = srgbHex(0x080a0c);
const Colour kStripText = srgbHex(0xd8dde2);
const Colour kStripDim = srgbHex(0x8a949c);
const Colour kHalo = srgbHex(0x05070a);

struct Rect {
  int x0, y0, x1, y1;
  bool overlaps(const Rect& o) const { return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1; }
};

// Labels placed so far: a new one goes where it overlaps none of them.
struct LabelPlacer {
  Image& image;
  int limitY;  // labels stay above this row (the strip)
  std::vector<Rect> taken;

  // Tries the four corners around `at`, `gap` pixels off; returns whether it was drawn.
  bool place(glm::dvec2 at, const std::string& text, const TextStyle& st, double gap) {
    const int w = textWidth(text, st.scale), h = textHeight(st.scale);
    const int pad = st.scale;
    const glm::dvec2 offsets[] = {
        {gap, -gap - h}, {gap, gap}, {-gap - w, -gap - h}, {-gap - w, gap}};
    for (const auto& o : offsets) {
      const int x = int(std::lround(at.x + o.x)), y = int(std::lround(at.y + o.y));
      const Rect r{x - pad, y - pad, x + w + pad, y + h + pad};
      if (r.x0 < 0 || r.y0 < 0 || r.x1 > image.width || r.y1 > limitY) continue;
      if (std::any_of(taken.begin(), taken.end(), [&](const Rect& t) { return t.overlaps(r); }))
        continue;
      taken.push_back(r);
      drawText(image, x, y, text, st);
      return true;
    }
    return false;
  }
  void reserve(glm::dvec2 at, double half) {
    taken.push_back(
        {int(at.x - half), int(at.y - half), int(at.x + half + 1), int(at.y + half + 1)});
  }
};

// The largest 1, 2 or 5 times a power of ten not above `limit`.
double niceBelow(double limit) {
  const double p = std::pow(10.0, std::floor(std::log10(limit)));
  for (double m : {5.0, 2.0, 1.0})
    if (m * p <= limit) return m * p;
  return p;
}

std::string unitsLabel(double v) {
  std::string s = tickLabel(v, v < 1 ? int(std::ceil(-std::log10(v))) : 0);
  return s + (v == 1 ? " unit" : " units");
}

}  // namespace

glm::dvec2 planPixel(const PlanProjection& p, glm::dvec2 g) {
  return {((g.x - p.centre.x) / p.height + 0.5) * p.size,
          (0.5 - (g.y - p.centre.y) / p.height) * p.size};
}

glm::dvec2 planGround(const PlanProjection& p, glm::dvec2 px) {
  return {p.centre.x + (px.x / p.size - 0.5) * p.height,
          p.centre.y + (0.5 - px.y / p.size) * p.height};
}

Camera planCamera(const PlanProjection& p) {
  Camera c;
  c.position = {p.centre.x, p.ground + p.height, p.centre.y};
  c.heading = 0;
  c.tilt = -90;
  c.lensAngle = lensAngleForScreen(1.0, 1.0);
  c.aspect = 1.0;
  return c;
}

WireView planWireView(const PlanProjection& p) {
  const Camera c = planCamera(p);
  return p.parallel ? parallelView(c, p.height, p.size, p.size)
                    : perspectiveView(c, p.size, p.size);
}

Colour objectColour(table::ObjectKind kind, int n) {
  static const Colour cameras[] = {srgbHex(0xff3b30), srgbHex(0xff8a70), srgbHex(0xd81b60),
                                   srgbHex(0xffb020)};
  static const Colour cast[] = {srgbHex(0x34e05a), srgbHex(0xa8f060), srgbHex(0x10c0a0),
                                srgbHex(0xd0ffb0)};
  static const Colour lights[] = {srgbHex(0x3d7bff), srgbHex(0x70c8ff), srgbHex(0x9a70ff),
                                  srgbHex(0xb0c8ff)};
  const int i = ((n % 4) + 4) % 4;
  switch (kind) {
    case table::ObjectKind::Camera:
      return cameras[i];
    case table::ObjectKind::Cast:
      return cast[i];
    case table::ObjectKind::Light:
      return lights[i];
  }
  return Colour(1.0f);
}

namespace {

std::pair<int, int> frameRange(const table::Table& t, std::optional<int> first,
                               std::optional<int> last) {
  return {std::max(first.value_or(t.firstFrame), t.firstFrame),
          std::min(last.value_or(t.lastFrame), t.lastFrame)};
}

}  // namespace

PlanProjection fitPlan(const table::Table& table, const std::vector<PlanTrack>& tracks,
                       std::optional<int> first, std::optional<int> last, bool parallel,
                       double ground, int size, const std::vector<glm::dvec2>& extra) {
  glm::dvec2 lo(1e300), hi(-1e300);
  auto take = [&](glm::dvec2 p) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) return;
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  };
  for (const auto& t : tracks) {
    for (auto p : t.points) take(p);
    for (auto p : t.controlVertices) take(p);
  }
  const auto [a, b] = frameRange(table, first, last);
  for (const auto& r : table.rows)
    if (r.frame >= a && r.frame <= b) take({r.position[0], r.position[2]});
  for (auto p : extra) take(p);
  PlanProjection p;
  p.parallel = parallel;
  p.ground = ground;
  p.size = size;
  if (lo.x > hi.x) return p;  // nothing to show: the default field about the origin
  p.centre = 0.5 * (lo + hi);
  p.height = std::max(std::max(hi.x - lo.x, hi.y - lo.y) * 1.15, 2.0);
  return p;
}

Image renderPlan(const table::Table& table, const std::vector<PlanTrack>& tracks,
                 const PlanRequest& req, PlanLayout* layoutOut) {
  PlanLayout layout;
  const PlanProjection& proj = req.projection;
  const int S = std::max(proj.size, 64);
  const auto [first, last] = frameRange(table, req.first, req.last);
  const int ts = std::max(1, S / 512);         // text scale for names and the strip
  const int ls = std::max(1, S / 900);         // text scale for frame numbers
  const double lw = std::max(2.0, S / 420.0);  // track line width
  const double square = std::max(5.0, S / 150.0);
  const double headingLength = std::max(12.0, S / 42.0);

  // The objects: colour, kind order, legend text.
  std::map<int, Colour> colours;
  std::map<int, const table::ObjectInfo*> info;
  {
    std::map<table::ObjectKind, int> nth;
    for (const auto& o : table.objects) {
      colours[o.code] = objectColour(o.kind, nth[o.kind]++);
      info[o.code] = &o;
    }
  }

  // The legend strip's size: a title line, then entries flowing in lines.
  const int lineH = textHeight(ts) + 6 * ts;
  const int pad = 8 * ts;
  const int swatch = 26 * ts;
  std::vector<std::pair<int, int>> entryPos;  // per object: x, line
  int lines = 1;
  {
    int x = pad;
    for (const auto& o : table.objects) {
      const int w =
          swatch + textWidth(fmt::format("{} ({})", o.name, table::kindName(o.kind)), ts) + 16 * ts;
      if (x + w > S - pad && x > pad) {
        x = pad;
        ++lines;
      }
      entryPos.push_back({x, lines});
      x += w;
    }
    if (!table.objects.empty()) ++lines;
  }
  const int stripH = pad * 2 + lines * lineH;
  Image im = makeImage(S, S + stripH);
  layout.stripTop = S;
  layout.pixelsPerUnit = S / proj.height;
  layout.trackWidth = lw;
  layout.squareSize = square;
  layout.headingLength = headingLength;

  // Ground: the picture, or a dark field with a grid.
  fillImage(im, kBackground);
  if (req.underlayImage && req.underlayImage->width == S && req.underlayImage->height == S) {
    std::copy(req.underlayImage->rgb.begin(), req.underlayImage->rgb.end(), im.rgb.begin());
  } else {
    const glm::dvec2 g0 = planGround(proj, {0, double(S)}), g1 = planGround(proj, {double(S), 0});
    const Ticks minor = niceTicks(g0.x, g1.x, 24), major = niceTicks(g0.x, g1.x, 5);
    const Ticks minorZ = niceTicks(g0.y, g1.y, 24), majorZ = niceTicks(g0.y, g1.y, 5);
    auto gridLines = [&](const Ticks& tx, const Ticks& tz, const Colour& c) {
      for (double x : tx.values) {
        const double px = std::floor(planPixel(proj, {x, 0}).x) + 0.5;  // crisp: one column
        drawLine(im, {px, 0}, {px, double(S)}, c);
      }
      for (double z : tz.values) {
        const double py = std::floor(planPixel(proj, {0, z}).y) + 0.5;
        drawLine(im, {0, py}, {double(S), py}, c);
      }
    };
    gridLines(minor, minorZ, kGridMinor);
    gridLines(major, majorZ, kGridMajor);
    const glm::dvec2 origin = glm::floor(planPixel(proj, {0, 0})) + 0.5;
    drawLine(im, {origin.x, 0}, {origin.x, double(S)}, kGridAxis);
    drawLine(im, {0, origin.y}, {double(S), origin.y}, kGridAxis);
    TextStyle gs;
    gs.scale = ls;
    gs.colour = kGridText;
    for (double x : major.values) {
      const double px = planPixel(proj, {x, 0}).x;
      if (px > 4 && px < S - 30)
        drawText(im, int(px) + 3, S - textHeight(ls) - 3, tickLabel(x, major.decimals), gs);
    }
    for (double z : majorZ.values) {
      const double py = planPixel(proj, {0, z}).y;
      if (py > 14 && py < S - 14)
        drawText(im, 3, int(py) - textHeight(ls) - 2, tickLabel(z, majorZ.decimals), gs);
    }
  }
  if (req.underlay) {
    WireSettings ws;
    ws.colour = Rgb(kUnderlay);
    ws.alpha = 0.85f;
    drawWire(im, *req.underlay, planWireView(proj), ws);
  }

  LabelPlacer labels{im, S, {}};
  // The scale bar's place, bottom right, kept clear of labels; drawn last.
  struct {
    double x0, x1, y, top;
    std::string label;
  } bar;
  {
    const double units = niceBelow(proj.height / 5.0);
    layout.scaleBarUnits = units;
    bar.label = unitsLabel(units);
    bar.x1 = S - 14.0 * ts;
    bar.x0 = bar.x1 - units * S / proj.height;
    bar.y = S - 13.0 * ts;
    bar.top = bar.y - textHeight(ts) - 10.0 * ts;
    labels.taken.push_back(
        {int(bar.x0) - 6 * ts, int(bar.top) - 4 * ts, int(bar.x1) + 6 * ts, int(bar.y) + 6 * ts});
  }
  TextStyle small;
  small.scale = ls;
  small.halo = true;
  small.haloColour = kHalo;
  TextStyle big = small;
  big.scale = ts;

  // Tracks, their control vertices and direction.
  for (const auto& t : tracks) {
    if (t.points.size() < 2) continue;
    const Colour c =
        t.riders.empty() || !colours.count(t.riders[0]) ? kUnused : colours[t.riders[0]];
    const Colour tint = mix(c, Colour(1.0f), 0.45f);
    if (!t.controlVertices.empty()) {
      std::vector<glm::dvec2> cv;
      for (auto v : t.controlVertices) cv.push_back(planPixel(proj, v));
      for (size_t i = 0; i + 1 < cv.size(); ++i) drawLine(im, cv[i], cv[i + 1], tint, 0.35f);
      if (t.closed && cv.size() > 2) drawLine(im, cv.back(), cv.front(), tint, 0.35f);
    }
    for (size_t i = 0; i + 1 < t.points.size(); ++i)
      drawThickLine(im, planPixel(proj, t.points[i]), planPixel(proj, t.points[i + 1]), lw, c);
    // Start: a dot; end: an arrowhead along the last segment (§3.3.1: tracks have a
    // direction).
    const glm::dvec2 s = planPixel(proj, t.points.front());
    fillDisc(im, s, lw * 1.6, c);
    if (!t.closed) {
      const glm::dvec2 e = planPixel(proj, t.points.back());
      glm::dvec2 d = e - planPixel(proj, t.points[t.points.size() - 2]);
      if (glm::length(d) > 0) {
        d = glm::normalize(d);
        const glm::dvec2 n(-d.y, d.x);
        const double L = 4.5 * lw;
        drawThickLine(im, e, e - L * d + 0.55 * L * n, lw, c);
        drawThickLine(im, e, e - L * d - 0.55 * L * n, lw, c);
      }
    }
    for (size_t i = 0; i < t.controlVertices.size(); ++i) {
      const glm::dvec2 v = planPixel(proj, t.controlVertices[i]);
      drawCross(im, v, 3.0 * lw + 3, std::max(1.0, lw * 0.6), tint, true);
    }
  }

  // Frame locations: squares, camera heading lines.
  std::map<int, std::vector<const table::Row*>> byObject;
  for (const auto& r : table.rows)
    if (r.frame >= first && r.frame <= last && r.visible &&
        (req.frames.empty() || std::binary_search(req.frames.begin(), req.frames.end(), r.frame)))
      byObject[r.object].push_back(&r);
  for (const auto& [code, rows] : byObject) {
    const Colour c = colours.count(code) ? colours[code] : kUnused;
    const bool camera = info.count(code) && info[code]->kind == table::ObjectKind::Camera;
    for (const table::Row* r : rows) {
      const glm::dvec2 p = planPixel(proj, {r->position[0], r->position[2]});
      if (camera && r == rows.front() && r->zoom > 0) {
        // The field of view at the first frame: a faint wedge of the lens angle.
        for (double side : {-0.5, 0.5}) {
          const double a = glm::radians(r->heading + side * r->zoom);
          drawLine(im, p, p + 3.0 * headingLength * glm::dvec2(std::sin(a), -std::cos(a)), c,
                   0.45f);
        }
      }
      if (camera) {
        const double h = glm::radians(r->heading);
        const glm::dvec2 d(std::sin(h), -std::cos(h));  // +z is up the picture
        drawThickLine(im, p, p + headingLength * d, std::max(1.0, lw * 0.6),
                      mix(c, Colour(1.0f), 0.25f));
      }
      drawSquare(im, p, square, std::max(1.0, lw * 0.5), c);
    }
  }

  // Names first (they matter most), then frame numbers, then control vertex numbers.
  for (const auto& [code, rows] : byObject) {
    if (!info.count(code) || rows.empty()) continue;
    big.colour = mix(colours[code], Colour(1.0f), 0.3f);
    labels.place(planPixel(proj, {rows.front()->position[0], rows.front()->position[2]}),
                 info[code]->name, big, square);
  }
  for (const auto& t : tracks) {
    if (t.points.size() < 2) continue;
    TextStyle dim = small;
    dim.colour = kStripDim;
    labels.place(planPixel(proj, t.points.front()), t.name, dim, lw * 2 + 2);
  }
  for (const auto& [code, rows] : byObject) {
    small.colour = mix(colours.count(code) ? colours[code] : kUnused, Colour(1.0f), 0.5f);
    std::vector<int> want = {rows.front()->frame, rows.back()->frame};
    if (auto it = req.labelFrames.find(code); it != req.labelFrames.end())
      want.insert(want.end(), it->second.begin(), it->second.end());
    if (req.labelEvery > 0)
      for (const table::Row* r : rows)
        if ((r->frame - first) % req.labelEvery == 0) want.push_back(r->frame);
    std::sort(want.begin(), want.end());
    want.erase(std::unique(want.begin(), want.end()), want.end());
    glm::dvec2 lastAt(1e300);
    for (const table::Row* r : rows) {
      if (!std::binary_search(want.begin(), want.end(), r->frame)) continue;
      const glm::dvec2 p = planPixel(proj, {r->position[0], r->position[2]});
      if (glm::length(p - lastAt) < 1.0) continue;  // a hold: the frame where it began
      lastAt = p;
      labels.place(p, std::to_string(r->frame), small, 0.5 * square + 1);
    }
  }
  for (const auto& t : tracks) {
    TextStyle dim = small;
    dim.colour = kStripDim;
    for (size_t i = 0; i < t.controlVertices.size(); ++i)
      labels.place(planPixel(proj, t.controlVertices[i]), std::to_string(i), dim, 1.5 * lw + 3);
  }

  // The scale bar, bottom right on the plan over a dark backing.
  fillRect(im, bar.x0 - 6 * ts, bar.top - 4 * ts, bar.x1 + 6 * ts, bar.y + 6 * ts, kStrip, 0.8f);
  fillRect(im, bar.x0, bar.y - ts, bar.x1, bar.y + ts, kStripText);
  fillRect(im, bar.x0, bar.y - 5 * ts, bar.x0 + 2 * ts, bar.y + ts, kStripText);
  fillRect(im, bar.x1 - 2 * ts, bar.y - 5 * ts, bar.x1, bar.y + ts, kStripText);
  {
    TextStyle st;
    st.scale = ts;
    st.colour = kStripText;
    drawText(im, int(0.5 * (bar.x0 + bar.x1)) - textWidth(bar.label, ts) / 2, int(bar.top),
             bar.label, st);
  }

  // The strip: title and legend.
  fillRect(im, 0, S, S, S + stripH, kStrip);
  drawLine(im, {0, S + 0.5}, {double(S), S + 0.5}, kGridAxis);
  TextStyle title;
  title.scale = ts;
  title.colour = kStripText;
  std::string head = fmt::format("scene {}", table.sceneNumber);
  if (!table.title.empty()) head += fmt::format(" \"{}\"", table.title);
  head += fmt::format("  frames {}-{}", first, last);
  if (!req.subtitle.empty()) head += "  " + req.subtitle;
  drawText(im, pad, S + pad, head, title);
  for (size_t i = 0; i < table.objects.size(); ++i) {
    const auto& o = table.objects[i];
    const Colour c = colours[o.code];
    const int x = entryPos[i].first;
    const int y = S + pad + entryPos[i].second * lineH;
    const double my = y + 0.5 * textHeight(ts);
    drawThickLine(im, {x + 1.0, my}, {x + swatch - 8.0 * ts, my}, lw, c);
    drawSquare(im, {x + 0.5 * (swatch - 8 * ts), my}, square, std::max(1.0, lw * 0.5), c);
    TextStyle st = title;
    st.colour = mix(c, Colour(1.0f), 0.35f);
    drawText(im, x + swatch, y, o.name, st);
    st.colour = kStripDim;
    drawText(im, x + swatch + textWidth(o.name + " ", ts), y,
             fmt::format("({})", table::kindName(o.kind)), st);
  }
  if (layoutOut) *layoutOut = std::move(layout);
  return im;
}

}  // namespace ctl::runtime
