#include "runtime/trace/tracer.h"

#include <embree3/rtcore.h>
#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "runtime/image/image_io.h"
#include "runtime/trace/camera.h"
#include "runtime/trace/csg.h"
#include "runtime/trace/sampling.h"
#include "runtime/trace/shapes.h"

namespace ctl::runtime {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// One primitive of one instance, ready to meet world rays.
struct PlacedPrimitive {
  Shape shape = Shape::Sphere;  // the table's primitive's
  double tube = 0.25;
  Mat4 unitFromWorld{1.0};
  glm::dmat3 normalToWorld{1.0};  // inverse transpose of world-from-unit
  Aabb unitBox;
  bool degenerate = false;  // a zero or non-finite scale: it contains nothing
};

struct Texture {
  Image image;
};

// One solid of one instance: one Embree user primitive.
struct PlacedSolid {
  int instance = 0;
  const CsgTree* tree = nullptr;
  Material material;
  int texture = -1;  // index into TracerState::textures
  Aabb worldBounds;
  std::string label;  // for messages: "instance 2, model 'robot', solid 0"
};

struct Hit {
  double t = kInf;
  int solid = -1;
  Boundary boundary;
};

// Where a ray is in or out of a translucent solid.
struct Medium {
  bool inside = false;
  double attenRate = 0.0;
};

}  // namespace

struct TracerState {
  Scene scene;
  std::vector<std::vector<PlacedPrimitive>> instances;  // per instance, per model primitive
  std::vector<PlacedSolid> solids;
  std::vector<Texture> textures;
  bool anyTranslucent = false;
  std::string embreeError;
  RTCDevice device = nullptr;
  RTCScene rtcScene = nullptr;
  unsigned geomID = RTC_INVALID_GEOMETRY_ID;
};

namespace {

// An Embree query extended with what the callbacks need: the ray in double precision
// and the best crossing so far (Embree passes the context to the callbacks unchanged).
struct QueryContext {
  QueryContext(const TracerState& st, const Ray& r, double lo, double hi)
      : state(&st), ray(r), tmin(lo), tmax(hi) {
    rtcInitIntersectContext(&base);
  }
  RTCIntersectContext base;
  const TracerState* state = nullptr;
  Ray ray;
  double tmin = 0.0;
  double tmax = kInf;
  Hit best;
};

class InstanceLeaves : public LeafSpans {
 public:
  InstanceLeaves(const std::vector<PlacedPrimitive>& prims, const Ray& ray)
      : prims_(prims), ray_(ray) {}

  void spans(int primitive, double lo, double hi, SpanList& out) const override {
    const PlacedPrimitive& p = prims_[static_cast<std::size_t>(primitive)];
    if (p.degenerate) return;
    const Ray local{Vec3(p.unitFromWorld * glm::dvec4(ray_.origin, 1.0)),
                    Vec3(p.unitFromWorld * glm::dvec4(ray_.direction, 0.0))};
    if (!overlapsBox(local, p.unitBox, lo, hi)) return;
    intersectUnit(p.shape, p.tube, local, primitive, out);
  }

 private:
  // Slab test against a slightly enlarged box: a cheap early exit before the shape.
  static bool overlapsBox(const Ray& r, const Aabb& box, double lo, double hi) {
    for (int a = 0; a < 3; ++a) {
      const double pad = 1e-9 * (1.0 + box.hi[a] - box.lo[a]);
      const double l = box.lo[a] - pad, h = box.hi[a] + pad;
      if (r.direction[a] == 0.0) {
        if (r.origin[a] < l || r.origin[a] > h) return false;
        continue;
      }
      double t1 = (l - r.origin[a]) / r.direction[a], t2 = (h - r.origin[a]) / r.direction[a];
      if (t1 > t2) std::swap(t1, t2);
      lo = std::max(lo, t1);
      hi = std::min(hi, t2);
      if (lo > hi) return false;
    }
    return true;
  }

  const std::vector<PlacedPrimitive>& prims_;
  const Ray& ray_;
};

// The solid's first crossing with lo < t < hi.
bool crossSolid(const TracerState& st, int solid, const Ray& ray, double lo, double hi,
                Boundary& out) {
  const PlacedSolid& s = st.solids[static_cast<std::size_t>(solid)];
  const InstanceLeaves leaves(st.instances[static_cast<std::size_t>(s.instance)], ray);
  SpanList spans;
  evaluateCsg(*s.tree, leaves, lo, hi, spans);
  const Boundary* b = firstCrossing(spans, lo, hi);
  if (!b) return false;
  out = *b;
  return true;
}

float roundUp(double t) {
  if (std::isinf(t)) return std::numeric_limits<float>::infinity();
  return std::nextafter(static_cast<float>(t), std::numeric_limits<float>::infinity());
}

// The solid's box, padded so that Embree's single-precision traversal (the ray's origin
// and direction rounded to float) never culls a solid the double-precision ray meets.
void boundsCallback(const RTCBoundsFunctionArguments* args) {
  const auto* st = static_cast<const TracerState*>(args->geometryUserPtr);
  const Aabb& b = st->solids[args->primID].worldBounds;
  const double reach = std::max(glm::length(b.lo), glm::length(b.hi));
  const double pad = 1e-4 * (1.0 + reach);
  args->bounds_o->lower_x = static_cast<float>(b.lo.x - pad);
  args->bounds_o->lower_y = static_cast<float>(b.lo.y - pad);
  args->bounds_o->lower_z = static_cast<float>(b.lo.z - pad);
  args->bounds_o->upper_x = static_cast<float>(b.hi.x + pad);
  args->bounds_o->upper_y = static_cast<float>(b.hi.y + pad);
  args->bounds_o->upper_z = static_cast<float>(b.hi.z + pad);
}

void intersectCallback(const RTCIntersectFunctionNArguments* args) {
  if (args->N != 1 || !args->valid[0]) return;  // only rtcIntersect1 is used
  auto* ctx = reinterpret_cast<QueryContext*>(args->context);
  const int solid = static_cast<int>(args->primID);
  // Equal t: the lower-numbered solid wins, whatever order Embree visits them in.
  const double hi = ctx->best.solid < 0 ? ctx->tmax : std::nextafter(ctx->best.t, kInf);
  Boundary b;
  if (!crossSolid(*ctx->state, solid, ctx->ray, ctx->tmin, hi, b)) return;
  if (ctx->best.solid >= 0 && !(b.t < ctx->best.t || solid < ctx->best.solid)) return;
  ctx->best = Hit{b.t, solid, b};
  RTCRayN* ray = RTCRayHitN_RayN(args->rayhit, 1);
  RTCHitN* hit = RTCRayHitN_HitN(args->rayhit, 1);
  RTCRayN_tfar(ray, 1, 0) = roundUp(b.t);
  RTCHitN_Ng_x(hit, 1, 0) = static_cast<float>(b.normal.x);
  RTCHitN_Ng_y(hit, 1, 0) = static_cast<float>(b.normal.y);
  RTCHitN_Ng_z(hit, 1, 0) = static_cast<float>(b.normal.z);
  RTCHitN_u(hit, 1, 0) = 0.0f;
  RTCHitN_v(hit, 1, 0) = 0.0f;
  RTCHitN_primID(hit, 1, 0) = args->primID;
  RTCHitN_geomID(hit, 1, 0) = ctx->state->geomID;
  RTCHitN_instID(hit, 1, 0, 0) = args->context->instID[0];
}

void occludedCallback(const RTCOccludedFunctionNArguments* args) {
  if (args->N != 1 || !args->valid[0]) return;  // only rtcOccluded1 is used
  auto* ctx = reinterpret_cast<QueryContext*>(args->context);
  Boundary b;
  if (crossSolid(*ctx->state, static_cast<int>(args->primID), ctx->ray, ctx->tmin, ctx->tmax, b))
    RTCRayN_tfar(args->ray, 1, 0) = -std::numeric_limits<float>::infinity();
}

void errorCallback(void* user, RTCError code, const char* message) {
  auto* error = static_cast<std::string*>(user);
  if (!error->empty()) *error += "; ";
  *error += fmt::format("Embree error {}: {}", static_cast<int>(code), message ? message : "");
}

RTCRay embreeRay(const Ray& ray, double tmax) {
  RTCRay r{};
  r.org_x = static_cast<float>(ray.origin.x);
  r.org_y = static_cast<float>(ray.origin.y);
  r.org_z = static_cast<float>(ray.origin.z);
  r.dir_x = static_cast<float>(ray.direction.x);
  r.dir_y = static_cast<float>(ray.direction.y);
  r.dir_z = static_cast<float>(ray.direction.z);
  r.tnear = 0.0f;  // the callbacks apply the exact tmin
  r.tfar = roundUp(tmax);
  r.mask = 0xffffffffu;
  r.time = 0.0f;
  r.flags = 0;
  r.id = 0;
  return r;
}

// Rays cast by this thread; render() counts each primary sample's share.
thread_local std::uint64_t tlRays = 0;

Hit nearest(const TracerState& st, const Ray& ray, double tmin, double tmax) {
  ++tlRays;
  QueryContext ctx(st, ray, tmin, tmax);
  if (!st.rtcScene) return ctx.best;
  RTCRayHit rh{};
  rh.ray = embreeRay(ray, tmax);
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(st.rtcScene, &ctx.base, &rh);
  return ctx.best;
}

bool occluded(const TracerState& st, const Ray& ray, double tmin, double tmax) {
  ++tlRays;
  QueryContext ctx(st, ray, tmin, tmax);
  if (!st.rtcScene) return false;
  RTCRay r = embreeRay(ray, tmax);
  rtcOccluded1(st.rtcScene, &ctx.base, &r);
  return r.tfar < 0.0f;
}

// ---------------------------------------------------------------- shading

double luminanceMax(const Rgb& c) {
  return std::max({c.r, c.g, c.b});
}

Vec3 reflectDir(const Vec3& d, const Vec3& n) {
  return d - 2.0 * glm::dot(d, n) * n;
}

// Refraction of unit d through unit n (facing against d) with eta = n1 / n2; false on
// total internal reflection.
bool refractDir(const Vec3& d, const Vec3& n, double eta, Vec3& out) {
  const double cosi = -glm::dot(d, n);
  const double k = 1.0 - eta * eta * (1.0 - cosi * cosi);
  if (k < 0.0) return false;
  out = glm::normalize(eta * d + (eta * cosi - std::sqrt(k)) * n);
  return true;
}

Rgb sampleTexture(const Image& img, double u, double v, bool wrapV) {
  const double x = u * img.width - 0.5, y = v * img.height - 0.5;
  const double fx = std::floor(x), fy = std::floor(y);
  const double ax = x - fx, ay = y - fy;
  auto wrap = [](long i, int n) { return static_cast<int>(((i % n) + n) % n); };
  auto at = [&](long i, long j) {
    const int xi = wrap(i, img.width);
    const int yj =
        wrapV ? wrap(j, img.height) : static_cast<int>(std::clamp<long>(j, 0, img.height - 1));
    return Rgb(pixelAt(img, xi, yj));
  };
  const long i = static_cast<long>(fx), j = static_cast<long>(fy);
  return (1 - ay) * ((1 - ax) * at(i, j) + ax * at(i + 1, j)) +
         ay * ((1 - ax) * at(i, j + 1) + ax * at(i + 1, j + 1));
}

Rgb textureColour(const TracerState& st, const PlacedSolid& solid, const PlacedPrimitive& prim,
                  const Vec3& local) {
  const Image& img = st.textures[static_cast<std::size_t>(solid.texture)].image;
  TextureMapping mapping = solid.material.mapping;
  if (mapping == TextureMapping::automatic)
    mapping = prim.shape == Shape::Plane ? TextureMapping::planar : TextureMapping::spherical;
  if (mapping == TextureMapping::spherical) {
    const double len = glm::length(local);
    const double u = 0.5 + std::atan2(local.x, -local.z) / (2.0 * std::numbers::pi);
    const double lat = len > 0.0 ? std::asin(std::clamp(local.y / len, -1.0, 1.0)) : 0.0;
    return sampleTexture(img, u, 0.5 - lat / std::numbers::pi, false);
  }
  if (prim.shape == Shape::Plane)
    return sampleTexture(img, local.x - std::floor(local.x), -local.z - std::floor(-local.z), true);
  const Aabb& b = prim.unitBox;
  const double u = std::clamp((local.x - b.lo.x) / (b.hi.x - b.lo.x), 0.0, 1.0);
  const double v = std::clamp((b.hi.y - local.y) / (b.hi.y - b.lo.y), 0.0, 1.0);
  return sampleTexture(img, u, v, false);
}

// What a shadow ray from p toward a light lets through: 0 behind an opaque solid; a
// translucent one passes its translucency × colour, attenuated along its inside.
Rgb transmittance(const TracerState& st, const Vec3& p, const Vec3& toLight, double distance) {
  const Ray ray{p, toLight};
  if (!st.anyTranslucent) return occluded(st, ray, kSurfaceEpsilon, distance) ? Rgb(0.0) : Rgb(1.0);
  Rgb through(1.0);
  double tmin = kSurfaceEpsilon, enteredAt = 0.0;
  for (int i = 0; i < 64; ++i) {
    const Hit h = nearest(st, ray, tmin, distance);
    if (h.solid < 0) return through;
    const PlacedSolid& s = st.solids[static_cast<std::size_t>(h.solid)];
    const Material& m = s.material;
    if (m.translucency <= 0.0) return Rgb(0.0);
    const PlacedPrimitive& prim = st.instances[static_cast<std::size_t>(s.instance)]
                                              [static_cast<std::size_t>(h.boundary.leaf)];
    const Vec3 n = prim.normalToWorld * h.boundary.normal;
    if (glm::dot(n, toLight) < 0.0) {  // entering
      through *= m.translucency * vec(m.colour);
      enteredAt = h.t;
    } else {
      through *= std::exp(-m.attenRate * (h.t - enteredAt));
    }
    if (luminanceMax(through) <= 0.0) return Rgb(0.0);
    tmin = h.t + kSurfaceEpsilon;
  }
  return through;
}

// A light's colour × intensity × spot cone at p, before shadowing; sets the unit
// direction and the distance to the light.
Rgb lightArriving(const Light& light, const Vec3& p, Vec3& toLight, double& distance) {
  if (light.type == LightType::Infinite) {
    toLight = -glm::normalize(light.direction);
    distance = kInf;
  } else {
    const Vec3 d = light.origin - p;
    distance = glm::length(d);
    if (distance <= 0.0) return Rgb(0.0);
    toLight = d / distance;
  }
  Rgb arriving = light.colour * light.intensity;
  if (light.type == LightType::Spot) {
    const double cosAngle = glm::dot(-toLight, glm::normalize(light.direction));
    const double half = glm::radians(0.5 * light.spotAngle);
    const double outer = std::cos(half);
    const double inner = std::cos(half * (1.0 - std::clamp(light.spotSoftness, 0.0, 1.0)));
    double w;
    if (cosAngle <= outer) {
      w = 0.0;
    } else if (cosAngle >= inner) {
      w = 1.0;
    } else {
      const double x = (cosAngle - outer) / (inner - outer);
      w = x * x * (3.0 - 2.0 * x);
    }
    arriving *= w;
  }
  return arriving;
}

Rgb traceRay(const TracerState& st, const RenderSettings& rs, const Ray& ray, double tmin,
             int depth, double weight, Medium medium);

// What a mirror-reflected or refracted ray adds: its material share × the surface colour
// × what it sees, `trace(weight)` for the ray's own weight. Nothing when no bounce is left
// (`more` false) or the ray would add less than the settings' minWeight.
template <typename Trace>
Rgb bounce(const RenderSettings& rs, bool more, double share, const Rgb& base, double weight,
           const Trace& trace) {
  if (!more || share <= 0.0) return Rgb(0.0);
  const double w = weight * share * luminanceMax(base);
  if (w <= rs.minWeight) return Rgb(0.0);
  return share * base * trace(w);
}

Rgb shade(const TracerState& st, const RenderSettings& rs, const Ray& ray, const Hit& hit,
          int depth, double weight, Medium medium) {
  const PlacedSolid& solid = st.solids[static_cast<std::size_t>(hit.solid)];
  const Material& m = solid.material;
  const PlacedPrimitive& prim = st.instances[static_cast<std::size_t>(solid.instance)]
                                            [static_cast<std::size_t>(hit.boundary.leaf)];
  const Vec3& d = ray.direction;
  const Vec3 p = ray.origin + hit.t * d;
  Vec3 n = prim.normalToWorld * hit.boundary.normal;
  const double nl = glm::length(n);
  n = nl > 0.0 ? n / nl : -d;
  const bool entering = glm::dot(d, n) < 0.0;

  Rgb base = vec(m.colour);
  if (solid.texture >= 0) {
    const Vec3 local = Vec3(prim.unitFromWorld * glm::dvec4(p, 1.0));
    base *= textureColour(st, solid, prim, local);
  }
  const bool more = depth < rs.maxDepth;

  // Inside a translucent solid, meeting its surface: only the way out (or back in).
  if (!entering && medium.inside) {
    if (!more) return Rgb(0.0);
    const Vec3 inward = -n;
    Vec3 dir;
    const Medium air;
    if (refractDir(d, inward, m.refraction, dir))
      return traceRay(st, rs, Ray{p, dir}, kSurfaceEpsilon, depth + 1, weight, air);
    return traceRay(st, rs, Ray{p, reflectDir(d, inward)}, kSurfaceEpsilon, depth + 1, weight,
                    medium);
  }

  const Vec3 facing = entering ? n : -n;  // a ray starting inside an opaque solid sees its inside
  Rgb colour = st.scene.ambient * m.surface * base;
  for (const Light& light : st.scene.lights) {
    Vec3 toLight;
    double distance;
    Rgb arriving = lightArriving(light, p, toLight, distance);
    const double cosine = glm::dot(facing, toLight);
    if (cosine <= 0.0 || luminanceMax(arriving) <= 0.0) continue;
    arriving *= transmittance(st, p, toLight, distance);
    if (luminanceMax(arriving) <= 0.0) continue;
    Rgb response = m.surface * cosine * base;
    if (m.reflection > 0.0) {
      const double highlight = glm::dot(reflectDir(-toLight, facing), -d);
      if (highlight > 0.0) response += Rgb(m.reflection * std::pow(highlight, m.shininess));
    }
    colour += arriving * response;
  }

  const Ray mirrored{p, reflectDir(d, facing)};
  colour += bounce(rs, more, m.mirror, base, weight, [&](double w) {
    return traceRay(st, rs, mirrored, kSurfaceEpsilon, depth + 1, w, medium);
  });
  colour += bounce(rs, more, m.translucency, base, weight, [&](double w) {
    Vec3 dir;
    if (!refractDir(d, facing, 1.0 / m.refraction, dir))  // total internal reflection
      return traceRay(st, rs, mirrored, kSurfaceEpsilon, depth + 1, w, medium);
    return traceRay(st, rs, Ray{p, dir}, kSurfaceEpsilon, depth + 1, w, Medium{true, m.attenRate});
  });
  return colour;
}

Rgb traceRay(const TracerState& st, const RenderSettings& rs, const Ray& ray, double tmin,
             int depth, double weight, Medium medium) {
  const Hit hit = nearest(st, ray, tmin, kInf);
  if (hit.solid < 0) return st.scene.background;
  Rgb colour = shade(st, rs, ray, hit, depth, weight, medium);
  if (medium.inside) {
    colour *= std::exp(-medium.attenRate * hit.t);
  } else if (st.scene.fog.density > 0.0) {
    const double f = std::exp(-st.scene.fog.density * hit.t);
    colour = f * colour + (1.0 - f) * st.scene.background;
  }
  return colour;
}

// ---------------------------------------------------------------- preparation

void prepare(TracerState& st) {
  const Scene& sc = st.scene;
  std::map<std::string, int> textureIndex;
  st.instances.resize(sc.instances.size());
  for (std::size_t i = 0; i < sc.instances.size(); ++i) {
    const Instance& inst = sc.instances[i];
    if (inst.model < 0 || inst.model >= static_cast<int>(sc.models.size()))
      throw std::runtime_error(fmt::format("instance {} names model {}, but the scene has {}", i,
                                           inst.model, sc.models.size()));
    const Model& model = sc.models[static_cast<std::size_t>(inst.model)];
    std::vector<Aabb> modelBoxes;
    for (const Primitive& p : model.primitives) {
      const Mat4 worldFromUnit = inst.transform * primitiveMatrix(p);
      PlacedPrimitive placed;
      placed.shape = p.shape;
      placed.tube = p.tube;
      const double det = glm::determinant(worldFromUnit);
      placed.degenerate = !(std::isfinite(det) && det != 0.0);
      if (!placed.degenerate) {
        placed.unitFromWorld = glm::inverse(worldFromUnit);
        placed.normalToWorld = glm::transpose(glm::dmat3(placed.unitFromWorld));
      }
      placed.unitBox = unitBounds(p.shape, p.tube);
      modelBoxes.push_back(transformBounds(primitiveMatrix(p), placed.unitBox));
      st.instances[i].push_back(placed);
    }
    for (std::size_t s = 0; s < model.solids.size(); ++s) {
      const Solid& solid = model.solids[s];
      const std::string label = fmt::format("instance {} (model '{}'), solid {}", i, model.name, s);
      std::string why;
      if (!validCsgTree(solid.tree, static_cast<int>(model.primitives.size()), &why))
        throw std::runtime_error(fmt::format("{}: {}", label, why));
      bool empty = false;
      const Aabb modelBox = csgBounds(solid.tree, modelBoxes, empty);
      if (empty) continue;
      PlacedSolid placed;
      placed.instance = static_cast<int>(i);
      placed.tree = &solid.tree;
      placed.material = solid.material;
      for (const MaterialOverride& o : inst.overrides) {
        if (o.material == solid.material.name) {
          placed.material = o.replacement;
          break;
        }
      }
      placed.worldBounds = transformBounds(inst.transform, modelBox);
      placed.label = label;
      const std::string& file = placed.material.texture;
      if (!file.empty()) {
        auto [it, added] = textureIndex.emplace(file, static_cast<int>(st.textures.size()));
        if (added) {
          std::string error;
          std::optional<Image> image = readImage(file, &error, kMaxTexturePixels);
          if (!image) throw std::runtime_error(fmt::format("{}: texture: {}", label, error));
          st.textures.push_back(Texture{std::move(*image)});
        }
        placed.texture = it->second;
      }
      st.anyTranslucent = st.anyTranslucent || placed.material.translucency > 0.0;
      st.solids.push_back(std::move(placed));
    }
  }

  st.device = rtcNewDevice(nullptr);
  if (!st.device)
    throw std::runtime_error(fmt::format("Embree: cannot create a device (error {})",
                                         static_cast<int>(rtcGetDeviceError(nullptr))));
  rtcSetDeviceErrorFunction(st.device, errorCallback, &st.embreeError);
  st.rtcScene = rtcNewScene(st.device);
  rtcSetSceneFlags(st.rtcScene, RTC_SCENE_FLAG_ROBUST);
  if (!st.solids.empty()) {
    RTCGeometry geometry = rtcNewGeometry(st.device, RTC_GEOMETRY_TYPE_USER);
    rtcSetGeometryUserPrimitiveCount(geometry, static_cast<unsigned>(st.solids.size()));
    rtcSetGeometryUserData(geometry, &st);
    rtcSetGeometryBoundsFunction(geometry, boundsCallback, nullptr);
    rtcSetGeometryIntersectFunction(geometry, intersectCallback);
    rtcSetGeometryOccludedFunction(geometry, occludedCallback);
    rtcCommitGeometry(geometry);
    st.geomID = rtcAttachGeometry(st.rtcScene, geometry);
    rtcReleaseGeometry(geometry);
  }
  rtcCommitScene(st.rtcScene);
  if (!st.embreeError.empty()) throw std::runtime_error(st.embreeError);
}

}  // namespace

Tracer::Tracer(const Scene& scene) : state_(std::make_unique<TracerState>()) {
  state_->scene = scene;
  try {
    prepare(*state_);
  } catch (...) {
    if (state_->rtcScene) rtcReleaseScene(state_->rtcScene);
    if (state_->device) rtcReleaseDevice(state_->device);
    throw;
  }
}

Tracer::~Tracer() {
  if (state_->rtcScene) rtcReleaseScene(state_->rtcScene);
  if (state_->device) rtcReleaseDevice(state_->device);
}

Rgb Tracer::trace(const Ray& ray, const RenderSettings& settings) const {
  const Ray unit{ray.origin, glm::normalize(ray.direction)};
  return traceRay(*state_, settings, unit, 0.0, 0, 1.0, Medium{});
}

Image Tracer::render(const RenderSettings& rs, RenderStats* stats) const {
  const CameraFrame frame =
      cameraFrame(state_->scene.camera, std::max(rs.width, 1), std::max(rs.height, 1));
  return samplePixels(
      rs,
      [&](double x, double y, std::uint64_t& rays) {
        const std::uint64_t before = tlRays;
        const Rgb c = traceRay(*state_, rs, primaryRay(frame, x, y), 0.0, 0, 1.0, Medium{});
        rays += tlRays - before;
        return c;
      },
      stats);
}

Image render(const Scene& scene, const RenderSettings& settings) {
  return Tracer(scene).render(settings);
}

}  // namespace ctl::runtime
