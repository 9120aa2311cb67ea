#include "runtime/wire/wire.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_inverse.hpp>
#include <numbers>

#include "runtime/trace/shapes.h"

namespace ctl::runtime {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr int kCircleSegments = 32;   // rims, parallels, meridians
constexpr int kContourSegments = 48;  // a sphere's outline
constexpr int kGenerators = 8;        // cylinder and cone side lines
constexpr int kPlaneHalfExtent = 20;  // the plane's grid, unit space
constexpr double kNear = 1e-3;        // near clipping plane, set units in front of the eye

// A line mesh: polylines, each a run of consecutive points.
struct UnitMesh {
  std::vector<Vec3> points;
  struct Run {
    int first = 0, count = 0;
  };
  std::vector<Run> runs;
  size_t segments = 0;

  void begin() { runs.push_back({int(points.size()), 0}); }
  void add(const Vec3& p) {
    points.push_back(p);
    if (++runs.back().count > 1) ++segments;
  }
  void line(const Vec3& a, const Vec3& b) {
    begin();
    add(a);
    add(b);
  }
  // A closed circle: centre c, radius r, in the plane spanned by unit u and v.
  void circle(const Vec3& c, const Vec3& u, const Vec3& v, double r, int n) {
    begin();
    for (int i = 0; i <= n; ++i) {
      const double a = 2.0 * kPi * (i % n) / n;
      add(c + r * (std::cos(a) * u + std::sin(a) * v));
    }
  }
};

UnitMesh buildMesh(Shape kind, double tube) {
  UnitMesh m;
  const Vec3 X(1, 0, 0), Y(0, 1, 0), Z(0, 0, 1);
  switch (kind) {
    case Shape::Sphere:
    case Shape::Ellipsoid:
      for (int i = 0; i < 6; ++i) {  // meridians every 30 degrees, as great circles
        const double a = kPi * i / 6;
        m.circle(Vec3(0.0), std::cos(a) * X + std::sin(a) * Z, Y, 1.0, kCircleSegments);
      }
      for (int lat = -60; lat <= 60; lat += 30) {
        const double a = glm::radians(double(lat));
        m.circle(std::sin(a) * Y, X, Z, std::cos(a), kCircleSegments);
      }
      break;
    case Shape::Cube: {
      for (int axis = 0; axis < 3; ++axis)
        for (int s = 0; s < 4; ++s) {
          Vec3 a(0.0), b(0.0);
          const int u = (axis + 1) % 3, v = (axis + 2) % 3;
          a[axis] = -0.5, b[axis] = 0.5;
          a[u] = b[u] = (s & 1) ? 0.5 : -0.5;
          a[v] = b[v] = (s & 2) ? 0.5 : -0.5;
          m.line(a, b);
        }
      break;
    }
    case Shape::Cylinder:
      m.circle(-0.5 * Y, X, Z, 1.0, kCircleSegments);
      m.circle(0.5 * Y, X, Z, 1.0, kCircleSegments);
      for (int i = 0; i < kGenerators; ++i) {
        const double a = 2.0 * kPi * i / kGenerators;
        const Vec3 r(std::cos(a), 0.0, std::sin(a));
        m.line(r - 0.5 * Y, r + 0.5 * Y);
      }
      break;
    case Shape::Cone:
      m.circle(-0.5 * Y, X, Z, 1.0, kCircleSegments);
      for (int i = 0; i < kGenerators; ++i) {
        const double a = 2.0 * kPi * i / kGenerators;
        m.line(Vec3(std::cos(a), -0.5, std::sin(a)), 0.5 * Y);
      }
      break;
    case Shape::Torus:
      for (int i = 0; i < 12; ++i) {  // tube circles
        const double a = 2.0 * kPi * i / 12;
        const Vec3 out(std::cos(a), 0.0, std::sin(a));
        m.circle(out, out, Y, tube, 16);
      }
      m.circle(Vec3(0.0), X, Z, 1.0 + tube, kContourSegments);
      m.circle(Vec3(0.0), X, Z, 1.0 - tube, kContourSegments);
      m.circle(tube * Y, X, Z, 1.0, kContourSegments);
      m.circle(-tube * Y, X, Z, 1.0, kContourSegments);
      break;
    case Shape::Plane:
      for (int i = -kPlaneHalfExtent; i <= kPlaneHalfExtent; ++i) {
        m.line(Vec3(i, 0, -kPlaneHalfExtent), Vec3(i, 0, kPlaneHalfExtent));
        m.line(Vec3(-kPlaneHalfExtent, 0, i), Vec3(kPlaneHalfExtent, 0, i));
      }
      break;
  }
  return m;
}

// The meshes of every kind; the torus's depends on its tube radius.
const UnitMesh& unitMesh(Shape kind, double tube) {
  static const UnitMesh meshes[] = {
      buildMesh(Shape::Cone, 0),      buildMesh(Shape::Cube, 0),  buildMesh(Shape::Cylinder, 0),
      buildMesh(Shape::Ellipsoid, 0), buildMesh(Shape::Plane, 0), buildMesh(Shape::Sphere, 0),
      buildMesh(Shape::Torus, 0.25),
  };
  if (kind == Shape::Torus && tube != 0.25) {
    thread_local UnitMesh custom;
    thread_local double customTube = -1.0;
    if (customTube != tube) {
      custom = buildMesh(kind, tube);
      customTube = tube;
    }
    return custom;
  }
  return meshes[int(kind)];
}

double luminance(const Rgb& c) {
  return 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b;
}

// A line colour that shows on the background: too little contrast and it is moved
// halfway to the opposite grey.
Colour visibleColour(const Rgb& c, const Rgb& background) {
  const double bg = luminance(background);
  if (std::abs(luminance(c) - bg) >= 0.12) return Colour(c);
  const Rgb grey(bg < 0.5 ? 0.8 : 0.15);
  return Colour(0.5 * c + 0.5 * grey);
}

// Camera-space-from-world as a matrix (rows right, up, forward; camera.h's
// toCameraSpace).
Mat4 cameraFromWorld(const CameraFrame& f) {
  Mat4 m(1.0);
  for (int col = 0; col < 3; ++col) {
    m[col][0] = f.right[col];
    m[col][1] = f.up[col];
    m[col][2] = f.forward[col];
  }
  m[3] = Mat4(m) * glm::dvec4(-f.position, 1.0);
  m[3][3] = 1.0;
  return m;
}

struct Drawer {
  Image& image;
  const WireView& view;
  Mat4 viewMatrix;
  double halfW, halfH;  // parallel: half the screen in set units
  std::vector<Vec3> cam;
  std::vector<glm::dvec2> px;

  Drawer(Image& img, const WireView& v) : image(img), view(v) {
    viewMatrix = cameraFromWorld(v.frame);
    halfW = 0.5 * v.parallelWidth;
    halfH = halfW * v.frame.height / v.frame.width;
  }

  glm::dvec2 toImage(const Vec3& c) const {
    if (!view.parallel) return cameraSpaceToImage(view.frame, c);
    return {(c.x / halfW + 1.0) * 0.5 * view.frame.width,
            (1.0 - c.y / halfH) * 0.5 * view.frame.height};
  }
  bool inFront(const Vec3& c) const { return view.parallel || c.z > kNear; }

  void segment(int i, int j, const Colour& colour, float alpha) {
    const bool fi = inFront(cam[i]), fj = inFront(cam[j]);
    if (fi && fj) {
      drawLine(image, px[i], px[j], colour, alpha);
    } else if (fi || fj) {
      const Vec3 &a = cam[i], &b = cam[j];
      const Vec3 cut = a + (kNear - a.z) / (b.z - a.z) * (b - a);
      drawLine(image, fi ? px[i] : toImage(cut), fj ? px[j] : toImage(cut), colour, alpha);
    }
  }

  // Every polyline of `mesh` placed by unit-to-camera matrix `m`.
  void mesh(const UnitMesh& mesh, const Mat4& m, const Colour& colour, float alpha) {
    const size_t n = mesh.points.size();
    cam.resize(n);
    px.resize(n);
    for (size_t i = 0; i < n; ++i) {
      cam[i] = Vec3(m * glm::dvec4(mesh.points[i], 1.0));
      if (inFront(cam[i])) px[i] = toImage(cam[i]);
    }
    for (const auto& run : mesh.runs)
      for (int k = 1; k < run.count; ++k) segment(run.first + k - 1, run.first + k, colour, alpha);
  }
};

// The eye (perspective: a point, w = 1) or the view direction (parallel: w = 0) in a
// primitive's unit space.
glm::dvec4 unitEye(const WireView& view, const Mat4& unitToWorldInverse) {
  const glm::dvec4 eye =
      view.parallel ? glm::dvec4(view.frame.forward, 0.0) : glm::dvec4(view.frame.position, 1.0);
  return unitToWorldInverse * eye;
}

// The view-dependent outline of a primitive, in unit space, appended to `out`.
void contourMesh(Shape kind, const glm::dvec4& e, UnitMesh& out) {
  const Vec3 p(e);
  const double w = e.w;
  switch (kind) {
    case Shape::Sphere:
    case Shape::Ellipsoid: {
      // Points x of the unit sphere with x . e = w: a circle about e w / |e|^2.
      const double e2 = glm::dot(p, p);
      if (e2 <= w * w || e2 == 0.0) return;  // the eye is inside
      const Vec3 n = p / std::sqrt(e2);
      const Vec3 u = glm::normalize(std::abs(n.y) < 0.9 ? glm::cross(n, Vec3(0, 1, 0))
                                                        : glm::cross(n, Vec3(1, 0, 0)));
      const Vec3 v = glm::cross(n, u);
      out.circle(p * (w / e2), u, v, std::sqrt(1.0 - w * w / e2), kContourSegments);
      return;
    }
    case Shape::Cylinder:
    case Shape::Cone: {
      // Generators at angle phi whose tangent plane holds the eye:
      // R cos(phi - alpha) = rhs.
      const double R = std::hypot(p.x, p.z), alpha = std::atan2(p.z, p.x);
      const double rhs = kind == Shape::Cylinder ? w : 0.5 * w - p.y;
      if (R <= std::abs(rhs) || R == 0.0) return;
      const double d = std::acos(rhs / R);
      for (double phi : {alpha - d, alpha + d}) {
        const Vec3 rim(std::cos(phi), -0.5, std::sin(phi));
        out.line(rim, kind == Shape::Cylinder ? rim + Vec3(0, 1, 0) : Vec3(0, 0.5, 0));
      }
      return;
    }
    default:
      return;
  }
}

// Indices of the primitives a solid's tree uses, in the order first met, each once.
void solidPrimitives(const Solid& solid, int primitiveCount, std::vector<int>& out) {
  out.clear();
  for (const CsgNode& node : solid.tree.nodes)
    if (node.op == CsgOp::Leaf && node.primitive >= 0 && node.primitive < primitiveCount &&
        std::find(out.begin(), out.end(), node.primitive) == out.end())
      out.push_back(node.primitive);
}

Rgb solidColour(const Solid& solid, const Instance& instance) {
  for (const auto& o : instance.overrides)
    if (o.material == solid.material.name) return vec(o.replacement.colour);
  return vec(solid.material.colour);
}

}  // namespace

WireView perspectiveView(const Camera& camera, int width, int height) {
  WireView v;
  v.frame = cameraFrame(camera, width, height);
  return v;
}

WireView parallelView(const Camera& camera, double screenWidth, int width, int height) {
  WireView v;
  v.frame = cameraFrame(camera, width, height);
  v.parallel = true;
  v.parallelWidth = screenWidth;
  return v;
}

std::optional<glm::dvec2> projectPoint(const WireView& view, const Vec3& point) {
  if (!view.parallel) return projectToImage(view.frame, point);
  Image none;
  const Drawer d(none, view);
  return d.toImage(toCameraSpace(view.frame, point));
}

Colour wireKindColour(Shape kind) {
  switch (kind) {
    case Shape::Cone:
      return {1.0f, 0.55f, 0.1f};
    case Shape::Cube:
      return {0.2f, 0.8f, 1.0f};
    case Shape::Cylinder:
      return {1.0f, 0.3f, 0.8f};
    case Shape::Ellipsoid:
      return {0.7f, 1.0f, 0.3f};
    case Shape::Plane:
      return {0.55f, 0.55f, 0.55f};
    case Shape::Sphere:
      return {1.0f, 0.9f, 0.2f};
    case Shape::Torus:
      return {0.6f, 0.5f, 1.0f};
  }
  return Colour(1.0f);
}

void drawWire(Image& image, const Scene& scene, const WireView& view, const WireSettings& settings,
              const std::vector<int>* only) {
  Drawer drawer(image, view);
  std::vector<int> prims;
  UnitMesh contour;
  for (size_t i = 0; i < scene.instances.size(); ++i) {
    if (only && std::find(only->begin(), only->end(), int(i)) == only->end()) continue;
    const Instance& inst = scene.instances[i];
    if (inst.model < 0 || inst.model >= int(scene.models.size())) continue;
    const Model& model = scene.models[inst.model];
    for (const Solid& solid : model.solids) {
      solidPrimitives(solid, int(model.primitives.size()), prims);
      const Colour matColour = settings.colour
                                   ? Colour(*settings.colour)
                                   : visibleColour(solidColour(solid, inst), settings.background);
      for (int pi : prims) {
        const Primitive& prim = model.primitives[pi];
        const Mat4 world = inst.transform * primitiveMatrix(prim);
        const Mat4 m = drawer.viewMatrix * world;
        const Colour colour = settings.colour || settings.colouring == WireColouring::material
                                  ? matColour
                                  : wireKindColour(prim.shape);
        const float alpha = prim.shape == Shape::Plane ? 0.35f * settings.alpha : settings.alpha;
        drawer.mesh(unitMesh(prim.shape, prim.tube), m, colour, alpha);
        if (settings.contours && prim.shape != Shape::Cube && prim.shape != Shape::Plane &&
            prim.shape != Shape::Torus) {
          contour.points.clear();
          contour.runs.clear();
          contourMesh(prim.shape, unitEye(view, glm::inverse(world)), contour);
          drawer.mesh(contour, m, colour, alpha);
        }
      }
    }
  }
}

Image renderWire(const Scene& scene, const WireSettings& settings) {
  Image image = makeImage(std::max(settings.width, 1), std::max(settings.height, 1));
  fillImage(image, Colour(settings.background));
  drawWire(image, scene, perspectiveView(scene.camera, image.width, image.height), settings);
  return image;
}

size_t wireSegmentCount(const Scene& scene, bool contours) {
  size_t n = 0;
  std::vector<int> prims;
  for (const Instance& inst : scene.instances) {
    if (inst.model < 0 || inst.model >= int(scene.models.size())) continue;
    const Model& model = scene.models[inst.model];
    for (const Solid& solid : model.solids) {
      solidPrimitives(solid, int(model.primitives.size()), prims);
      for (int pi : prims) {
        const Primitive& p = model.primitives[pi];
        n += unitMesh(p.shape, p.tube).segments;
        if (!contours) continue;
        if (p.shape == Shape::Sphere || p.shape == Shape::Ellipsoid)
          n += kContourSegments;
        else if (p.shape == Shape::Cylinder || p.shape == Shape::Cone)
          n += 2;
      }
    }
  }
  return n;
}

}  // namespace ctl::runtime
