#include "runtime/trace/tracer.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <glm/gtc/matrix_transform.hpp>
#include <random>
#include <stdexcept>

#include "runtime/image/image_io.h"
#include "runtime/trace/camera.h"
#include "runtime/trace/csg.h"
#include "runtime/trace/frame_reuse.h"

namespace ctl::runtime {
namespace {

// ---------------------------------------------------------------- scene helpers

Material matte(Rgb colour, std::string name = "matte") {
  Material m;
  m.name = std::move(name);
  m.colour = tableVec(colour);
  return m;
}

Primitive prim(Shape kind, Vec3 centre, Vec3 scale, Vec3 rotation = Vec3(0.0)) {
  Primitive p;
  p.shape = kind;
  p.centre = tableVec(centre);
  p.scale = tableVec(scale);
  p.rotation = tableVec(rotation);
  return p;
}

// A model of one solid made of one primitive.
Model single(Primitive p, Material m) {
  Model model;
  model.primitives.push_back(p);
  Solid s;
  csgLeaf(s.tree, 0);
  s.material = std::move(m);
  model.solids.push_back(std::move(s));
  return model;
}

// A model of one solid `a op b`.
Model combined(Primitive a, CsgOp op, Primitive b, Material m) {
  Model model;
  model.primitives = {a, b};
  Solid s;
  csgCombine(s.tree, op, csgLeaf(s.tree, 0), csgLeaf(s.tree, 1));
  s.material = std::move(m);
  model.solids.push_back(std::move(s));
  return model;
}

void place(Scene& scene, Model model, Mat4 transform = Mat4(1.0)) {
  scene.models.push_back(std::move(model));
  scene.instances.push_back(Instance{static_cast<int>(scene.models.size()) - 1, transform, {}});
}

Light lightAt(Vec3 origin) {
  Light l;
  l.type = LightType::Point;
  l.origin = origin;
  return l;
}

// Camera at (0, 0, -5) looking along +z; a light beside it; blue background.
Scene baseScene() {
  Scene s;
  s.camera.position = {0, 0, -5};
  s.camera.lensAngle = 40;
  s.background = {0, 0, 1};
  s.ambient = Rgb(0.1);
  s.lights.push_back(lightAt({0, 0, -10}));
  return s;
}

RenderSettings small(int samples = 1) {
  RenderSettings r;
  r.width = 64;
  r.height = 48;
  r.samplesPerAxis = samples;
  return r;
}

Rgb at(const Image& img, glm::dvec2 p) {
  return Rgb(pixelAt(img, static_cast<int>(p.x), static_cast<int>(p.y)));
}

glm::dvec2 project(const Scene& s, const RenderSettings& r, Vec3 world) {
  const auto p = projectToImage(cameraFrame(s.camera, r.width, r.height), world);
  EXPECT_TRUE(p.has_value());
  return p.value_or(glm::dvec2(0.0));
}

// The one-sample ray through the centre of the pixel holding image point p.
Ray pixelRay(const Scene& s, const RenderSettings& r, glm::dvec2 p) {
  return primaryRay(cameraFrame(s.camera, r.width, r.height), std::floor(p.x) + 0.5,
                    std::floor(p.y) + 0.5);
}

// Where a ray enters and leaves a sphere.
Span sphereSpan(const Ray& ray, Vec3 centre, double radius) {
  SpanList s;
  intersectUnit(Shape::Sphere, 0, Ray{(ray.origin - centre) / radius, ray.direction / radius}, 0,
                s);
  EXPECT_EQ(s.size(), 1u);
  return s.empty() ? Span{} : s[0];
}

double lum(const Rgb& c) {
  return (c.r + c.g + c.b) / 3.0;
}
bool isBackground(const Rgb& c) {
  return c.b > 0.99 && c.r < 0.01 && c.g < 0.01;
}
bool isRed(const Rgb& c) {
  return c.r > 0.2 && c.r > 3 * c.g && c.r > 3 * c.b;
}

// ---------------------------------------------------------------- geometry

TEST(Tracer, SphereCoversExactlyTheExpectedPixels) {
  Scene s = baseScene();
  place(s, single(prim(Shape::Sphere, {0.5, -0.2, 1}, Vec3(1.0)), matte({1, 1, 1})));
  const RenderSettings r = small();
  const Image img = render(s, r);
  const CameraFrame f = cameraFrame(s.camera, r.width, r.height);
  int covered = 0;
  for (int y = 0; y < r.height; ++y) {
    for (int x = 0; x < r.width; ++x) {
      const Ray ray = primaryRay(f, x + 0.5, y + 0.5);
      const Vec3 toCentre = Vec3(0.5, -0.2, 1) - ray.origin;
      const Vec3 off = toCentre - glm::dot(toCentre, ray.direction) * ray.direction;
      const double miss = glm::length(off) - 1.0;
      if (std::abs(miss) < 1e-3) continue;  // too close to the silhouette to call
      const Rgb c(pixelAt(img, x, y));
      EXPECT_EQ(isBackground(c), miss > 0) << "pixel " << x << "," << y;
      covered += miss < 0;
    }
  }
  EXPECT_GT(covered, 150);
}

TEST(Tracer, DifferenceLeavesAHoleShowingTheBackground) {
  Scene s = baseScene();
  // A slab with a cylinder bored through it along z, toward the camera.
  place(s, combined(prim(Shape::Cube, {0, 0, 0}, {2, 2, 0.5}), CsgOp::Difference,
                    prim(Shape::Cylinder, {0, 0, 0}, {0.5, 2, 0.5}, {90, 0, 0}), matte({1, 1, 1})));
  const RenderSettings r = small();
  const Image img = render(s, r);
  EXPECT_TRUE(isBackground(at(img, project(s, r, {0, 0, -0.25}))));
  EXPECT_TRUE(isBackground(at(img, project(s, r, {0.3, 0.2, -0.25}))));
  const Rgb wall = at(img, project(s, r, {0.75, 0, -0.25}));
  EXPECT_FALSE(isBackground(wall));
  EXPECT_GT(lum(wall), 0.5);
  EXPECT_TRUE(isBackground(at(img, project(s, r, {1.3, 0, -0.25}))));
}

TEST(Tracer, IntersectionKeepsOnlyWhatBothShare) {
  Scene s = baseScene();
  // Seen from far off through a narrow lens, so outlines are nearly orthographic.
  s.camera.position = {0, 0, -50};
  s.camera.lensAngle = 4;
  // Sphere radius 1 ∩ cube edge 1.6: a cube with its corners rounded off.
  place(s, combined(prim(Shape::Sphere, {0, 0, 0}, Vec3(1.0)), CsgOp::Intersection,
                    prim(Shape::Cube, {0, 0, 0}, Vec3(1.6)), matte({1, 1, 1})));
  RenderSettings r = small();
  r.width = 128;
  r.height = 96;
  const Image img = render(s, r);
  EXPECT_FALSE(isBackground(at(img, project(s, r, {0, 0, 0}))));
  EXPECT_FALSE(isBackground(at(img, project(s, r, {0.7, 0, 0}))));
  EXPECT_FALSE(isBackground(at(img, project(s, r, {0.6, 0.6, 0}))));
  // Inside the sphere's outline but outside the cube's.
  EXPECT_TRUE(isBackground(at(img, project(s, r, {0, 0.9, 0}))));
  // Inside the cube's outline but outside the sphere's (a corner).
  EXPECT_TRUE(isBackground(at(img, project(s, r, {0.76, 0.76, 0}))));
}

TEST(Tracer, UnionShowsBothPartsAsOneSolid) {
  Scene s = baseScene();
  place(s, combined(prim(Shape::Sphere, {-1, 0, 0}, Vec3(0.6)), CsgOp::Union,
                    prim(Shape::Cube, {1, 0, 0}, Vec3(1.0)), matte({1, 1, 1})));
  const RenderSettings r = small();
  const Image img = render(s, r);
  EXPECT_FALSE(isBackground(at(img, project(s, r, {-1, 0, -0.6}))));
  EXPECT_FALSE(isBackground(at(img, project(s, r, {1, 0, -0.5}))));
  EXPECT_TRUE(isBackground(at(img, project(s, r, {0, 0, 0}))));
}

TEST(Tracer, NestedCsgAndInstancesByTransform) {
  Scene s = baseScene();
  // (cube - sphere) ∩ cylinder, placed twice by transform.
  Model m;
  m.primitives = {prim(Shape::Cube, {0, 0, 0}, Vec3(1.0)),
                  prim(Shape::Sphere, {0, 0, -0.5}, Vec3(0.3)),
                  prim(Shape::Cylinder, {0, 0, 0}, {0.45, 2, 0.45}, {90, 0, 0})};
  Solid solid;
  const int hollow =
      csgCombine(solid.tree, CsgOp::Difference, csgLeaf(solid.tree, 0), csgLeaf(solid.tree, 1));
  csgCombine(solid.tree, CsgOp::Intersection, hollow, csgLeaf(solid.tree, 2));
  solid.material = matte({1, 1, 1});
  m.solids.push_back(solid);
  s.models.push_back(m);
  s.instances.push_back(Instance{0, glm::translate(Mat4(1.0), Vec3(-1, 0, 0)), {}});
  s.instances.push_back(Instance{0, glm::translate(Mat4(1.0), Vec3(1, 0, 0)), {}});
  const RenderSettings r = small();
  const Image img = render(s, r);
  for (double x : {-1.0, 1.0}) {
    EXPECT_FALSE(isBackground(at(img, project(s, r, {x + 0.35, 0, -0.5}))));    // disc face
    EXPECT_TRUE(isBackground(at(img, project(s, r, {x + 0.48, 0.48, -0.5}))));  // cut corner
    // The dimple the sphere leaves is darker than the flat face (its normals turn away
    // from the light) but still solid.
    const Rgb dimple = at(img, project(s, r, {x + 0.1, 0.1, -0.45}));
    EXPECT_FALSE(isBackground(dimple));
  }
}

TEST(Tracer, TorusSeenFromAboveHasAHole) {
  Scene s = baseScene();
  s.camera.position = {0, 6, 0};
  s.camera.tilt = -90;
  s.lights = {lightAt({0, 10, 0})};
  place(s, single(prim(Shape::Torus, {0, 0, 0}, Vec3(1.0)), matte({1, 1, 1})));
  const RenderSettings r = small();
  const Image img = render(s, r);
  EXPECT_TRUE(isBackground(at(img, project(s, r, {0, 0, 0}))));
  EXPECT_TRUE(isBackground(at(img, project(s, r, {0.6, 0, 0}))));
  EXPECT_TRUE(isBackground(at(img, project(s, r, {0, 0, 1.4}))));
  for (Vec3 ring : {Vec3(1, 0.25, 0), Vec3(0, 0.25, 1), Vec3(-0.7, 0.25, -0.7)}) {
    const Rgb c = at(img, project(s, r, ring));
    EXPECT_GT(lum(c), 0.9) << ring.x << "," << ring.z;  // lit from straight above
  }
}

TEST(Tracer, ZeroScaleMakesNothing) {
  Scene s = baseScene();
  place(s, single(prim(Shape::Sphere, {0, 0, 0}, {0, 1, 1}), matte({1, 1, 1})));
  place(s, single(prim(Shape::Cube, {0, 0, 0}, Vec3(1.0)), matte({1, 1, 1})),
        glm::scale(Mat4(1.0), Vec3(1, 0, 1)));
  const Image img = render(s, small());
  for (std::size_t i = 0; i < img.rgb.size(); i += 3) EXPECT_EQ(img.rgb[i + 2], 1.0f);
}

// ---------------------------------------------------------------- light

// Green glass that bends nothing: a shadow through it is tinted green, never dark.
Material greenGlass() {
  Material glass = matte({0, 1, 0}, "glass");
  glass.surface = 0;
  glass.translucency = 0.8;
  glass.refraction = 1.0;
  return glass;
}

Scene groundScene() {
  Scene s;
  s.camera.position = {0, 3, -6};
  lookAt(s.camera, {0, 3, -6}, {0, -1, 0});
  s.camera.lensAngle = 60;
  s.background = {0, 0, 0};
  s.ambient = Rgb(0.1);
  s.lights.push_back(lightAt({0, 10, 0}));
  place(s, single(prim(Shape::Plane, {0, -1, 0}, Vec3(1.0)), matte({1, 1, 1})));
  return s;
}

TEST(Tracer, PointBelowASphereLitFromAboveIsInShadow) {
  Scene s = groundScene();
  place(s, single(prim(Shape::Sphere, {0, 0.5, 0}, Vec3(0.6)), matte({1, 1, 1})));
  const RenderSettings r = small();
  const Image img = render(s, r);
  const Rgb below = at(img, project(s, r, {0, -1, 0}));
  const Rgb aside = at(img, project(s, r, {2, -1, 0}));
  EXPECT_NEAR(lum(below), 0.1, 1e-6);  // ambient only
  EXPECT_GT(lum(aside), 0.5);
}

TEST(Tracer, ShadowRaysPassThroughCsgHoles) {
  Scene s = groundScene();
  // A box with a vertical hole: light reaches the ground under the hole only.
  place(s, combined(prim(Shape::Cube, {0, 0.5, 0}, {1.6, 0.3, 1.6}), CsgOp::Difference,
                    prim(Shape::Cylinder, {0, 0.5, 0}, {0.4, 1, 0.4}), matte({1, 1, 1})));
  RenderSettings r = small();
  r.width = 128;
  r.height = 96;
  const Image img = render(s, r);
  EXPECT_GT(lum(at(img, project(s, r, {0, -1, 0}))), 0.5);             // under the hole
  EXPECT_NEAR(lum(at(img, project(s, r, {0.65, -1, 0}))), 0.1, 1e-6);  // under the box
}

TEST(Tracer, TranslucentSolidsCastTintedShadows) {
  Scene s = groundScene();
  const Material glass = greenGlass();
  place(s, single(prim(Shape::Cube, {0, 0.5, 0}, {1.6, 0.3, 1.6}), glass));
  const RenderSettings r = small();
  const Image img = render(s, r);
  const Rgb below = at(img, project(s, r, {0, -1, 0}));
  EXPECT_GT(below.g, 0.5);
  EXPECT_NEAR(below.r, 0.1, 1e-6);
}

// A shadow ray that misses every translucent solid's box is settled without a query
// (tracer.cpp, transmittance); one through the box still meets the glass.
TEST(Tracer, ShadowRaysBesideGlassSeeNoGlass) {
  Scene bare = groundScene();
  Scene glassy = groundScene();
  const Material glass = greenGlass();
  place(glassy, single(prim(Shape::Cube, {0, 0.5, 0}, {1.6, 0.3, 1.6}), glass));
  const RenderSettings r = small();
  const Ray aside = pixelRay(bare, r, project(bare, r, {2.5, -1, 0}));
  const Ray below = pixelRay(bare, r, project(bare, r, {0, -1, 0}));
  EXPECT_EQ(Tracer(glassy).trace(aside, r), Tracer(bare).trace(aside, r));
  const Rgb tinted = Tracer(glassy).trace(below, r);
  EXPECT_GT(tinted.g, 0.5);
  EXPECT_NEAR(tinted.r, 0.1, 1e-6);
}

// Shadow rays first ask the opaque part that last stopped this thread's shadow rays
// toward the light (tracer.cpp, ShadowCache): whatever was traced before, on this tracer
// or another, each point gets the shadow it would get from a fresh tracer.
TEST(Tracer, ShadowCacheNeverChangesTheAnswer) {
  Scene opaque = groundScene();
  place(opaque, single(prim(Shape::Sphere, {0, 0.5, 0}, Vec3(0.6)), matte({1, 1, 1})));
  Scene glassy = groundScene();  // the same parts, the sphere now lets light through
  const Material glass = greenGlass();
  place(glassy, single(prim(Shape::Sphere, {0, 0.5, 0}, Vec3(0.6)), glass));
  const RenderSettings r = small();
  const Ray below = pixelRay(opaque, r, project(opaque, r, {0, -1, 0}));
  const Ray aside = pixelRay(opaque, r, project(opaque, r, {2, -1, 0}));
  const Rgb litFresh = Tracer(opaque).trace(aside, r);
  const Rgb tintedFresh = Tracer(glassy).trace(below, r);

  const Tracer first(opaque);
  EXPECT_NEAR(lum(first.trace(below, r)), 0.1, 1e-6);  // the sphere is cached
  EXPECT_EQ(first.trace(aside, r), litFresh);          // it does not stop this one
  EXPECT_NEAR(lum(first.trace(below, r)), 0.1, 1e-6);
  // Another tracer on this thread: the sphere's part has the same number there, but
  // it is translucent, so no opaque part stops the ray.
  const Tracer second(glassy);
  EXPECT_EQ(second.trace(below, r), tintedFresh);
  EXPECT_GT(tintedFresh.g, 0.5);
}

TEST(Tracer, SpotLightLightsOnlyItsCone) {
  Scene s = groundScene();
  s.lights.clear();
  Light spot;
  spot.type = LightType::Spot;
  spot.origin = {0, 4, 0};
  spot.direction = {0, -1, 0};
  spot.spotAngle = 40;  // radius at the ground: 5 tan 20° = 1.8
  s.lights.push_back(spot);
  const RenderSettings r = small();
  const Image img = render(s, r);
  EXPECT_GT(lum(at(img, project(s, r, {0, -1, 0}))), 0.9);
  EXPECT_NEAR(lum(at(img, project(s, r, {3, -1, 0}))), 0.1, 1e-6);
}

TEST(Tracer, InfiniteLightShinesAlongItsDirection) {
  Scene s = groundScene();
  s.lights.clear();
  Light sun;
  sun.type = LightType::Infinite;
  sun.direction = {0, -1, -1};  // 45 degrees down
  s.lights.push_back(sun);
  const RenderSettings r = small();
  const Image img = render(s, r);
  EXPECT_NEAR(lum(at(img, project(s, r, {0, -1, 0}))), 0.1 + std::sqrt(0.5), 1e-3);
}

TEST(Tracer, SpecularHighlightIsBrighterThanDiffuse) {
  Scene s = baseScene();
  s.lights = {lightAt({0, 0, -10})};
  Material shiny = matte({0.5, 0.5, 0.5});
  shiny.reflection = 1.0;
  shiny.shininess = 50;
  place(s, single(prim(Shape::Sphere, {0, 0, 0}, Vec3(1.0)), shiny));
  const RenderSettings r = small();
  const Image img = render(s, r);
  const Rgb centre = at(img, project(s, r, {0, 0, -1}));
  const Rgb off = at(img, project(s, r, {0.6, 0, -0.8}));
  EXPECT_GT(lum(centre), 1.0);  // 0.05 ambient + 0.5 diffuse + ~1 highlight
  EXPECT_LT(lum(off), 0.6);
}

TEST(Tracer, MirrorShowsTheReflectedObjectsColour) {
  Scene s = baseScene();
  s.background = {0, 0, 0};
  s.lights = {lightAt({0, 5, -5})};
  Material mirror = matte({1, 1, 1}, "mirror");
  mirror.surface = 0;
  mirror.mirror = 1;
  place(s, single(prim(Shape::Cube, {0, 0, 2}, {6, 6, 0.2}), mirror));
  // Behind the camera, so only the mirror can show it.
  place(s, single(prim(Shape::Sphere, {0, 0, -8}, Vec3(1.5)), matte({1, 0, 0})));
  const RenderSettings r = small();
  const Image img = render(s, r);
  const Rgb centre(pixelAt(img, 32, 24));
  EXPECT_TRUE(isRed(centre)) << centre.r << " " << centre.g << " " << centre.b;
  Scene dull = s;
  dull.models[0].solids[0].material.mirror = 0;
  const Rgb plain(pixelAt(render(dull, r), 32, 24));
  EXPECT_LT(lum(plain), 0.01);
}

// A wall behind a sphere: red on the left (x < 0), green on the right.
Scene lensScene(double refractionIndex, double attenuation) {
  Scene s = baseScene();
  s.background = {0, 0, 0};
  s.ambient = Rgb(1.0);
  s.lights.clear();
  place(s, single(prim(Shape::Cube, {-5, 0, 6}, {10, 10, 1}), matte({1, 0, 0})));
  place(s, single(prim(Shape::Cube, {5, 0, 6}, {10, 10, 1}), matte({0, 1, 0})));
  Material glass = matte({1, 1, 1}, "glass");
  glass.surface = 0;
  glass.translucency = 1;
  glass.refraction = refractionIndex;
  glass.attenRate = attenuation;
  place(s, single(prim(Shape::Sphere, {0, 0, 0}, Vec3(1.0)), glass));
  return s;
}

TEST(Tracer, RefractingSphereBendsRaysLikeALens) {
  const RenderSettings r = small();
  // Without bending, the left of the sphere shows the red (left) wall; a ball lens of
  // index 1.5 focuses 1.5 units behind its centre, so the wall appears swapped.
  const Scene straight = lensScene(1.0, 0);
  const Scene lens = lensScene(1.5, 0);
  const glm::dvec2 left = project(straight, r, {-0.3, 0, -0.95});
  const Rgb seenStraight = at(render(straight, r), left);
  const Rgb seenBent = at(render(lens, r), left);
  EXPECT_GT(seenStraight.r, 0.9);
  EXPECT_LT(seenStraight.g, 0.01);
  EXPECT_GT(seenBent.g, 0.9);
  EXPECT_LT(seenBent.r, 0.01);
}

TEST(Tracer, AttenuationDarkensLightThroughTheSolid) {
  const RenderSettings r = small();
  const Scene clearScene = lensScene(1.0, 0);
  const glm::dvec2 p = project(clearScene, r, {-0.3, 0, -0.95});
  const Rgb clear = at(render(clearScene, r), p);
  const Rgb murky = at(render(lensScene(1.0, 0.5), r), p);
  const Span chord = sphereSpan(pixelRay(clearScene, r, p), Vec3(0.0), 1.0);
  EXPECT_GT(clear.r, 0.99);
  EXPECT_NEAR(murky.r / clear.r, std::exp(-0.5 * (chord.out.t - chord.in.t)), 1e-5);
}

// A union's parts are Embree primitives of their own, but a ray inside one part does not
// see the surfaces of another where they are inside the union: the refracted ray in two
// overlapping glass spheres is attenuated over the union's chord, once, and the light
// through them in the shadow as well.
TEST(Tracer, RaysInsideAUnionCrossOnlyItsOuterSurface) {
  const RenderSettings r = small();
  Scene clearScene = lensScene(1.0, 0);
  Scene murkyScene = clearScene;
  Model& glass = murkyScene.models.back();
  glass.primitives.push_back(prim(Shape::Sphere, {0, 0, 0.8}, Vec3(1.0)));
  glass.solids[0].tree = {};
  csgCombine(glass.solids[0].tree, CsgOp::Union, csgLeaf(glass.solids[0].tree, 0),
             csgLeaf(glass.solids[0].tree, 1));
  glass.solids[0].material.attenRate = 0.5;
  const glm::dvec2 p = project(clearScene, r, {-0.3, 0, -0.95});
  const Ray ray = pixelRay(clearScene, r, p);
  const Span front = sphereSpan(ray, Vec3(0.0), 1.0);
  const Span back = sphereSpan(ray, Vec3(0, 0, 0.8), 1.0);
  ASSERT_LT(back.in.t, front.out.t);  // the spheres overlap along the ray
  const Rgb clear = at(render(clearScene, r), p);
  const Rgb murky = at(render(murkyScene, r), p);
  EXPECT_GT(clear.r, 0.99);
  EXPECT_NEAR(murky.r / clear.r, std::exp(-0.5 * (back.out.t - front.in.t)), 1e-5);

  // The shadow of the same union on the floor, straight below its middle: the light
  // passes the union's surface twice (in, out), tinting by colour × translucency once.
  Scene s = groundScene();
  Material green = matte({0, 1, 0}, "glass");
  green.surface = 0;
  green.translucency = 0.8;
  green.refraction = 1.0;
  Model twin = combined(prim(Shape::Sphere, {-0.3, 0.5, 0}, Vec3(0.6)), CsgOp::Union,
                        prim(Shape::Sphere, {0.3, 0.5, 0}, Vec3(0.6)), green);
  place(s, twin);
  const Image img = render(s, r);
  const Rgb below = at(img, project(s, r, {0, -1, 0}));
  Scene one = groundScene();
  place(one, single(prim(Shape::Sphere, {0, 0.5, 0}, Vec3(0.6)), green));
  const Rgb belowOne = at(render(one, r), project(one, r, {0, -1, 0}));
  EXPECT_GT(below.g, 0.5);
  EXPECT_NEAR(below.g, belowOne.g, 1e-6);  // the same as through a single sphere
}

TEST(Tracer, FogMovesPixelsTowardTheBackground) {
  Scene s = baseScene();
  s.background = {0.5, 0.5, 0.5};
  place(s, single(prim(Shape::Sphere, {-1.2, 0, 0}, Vec3(0.5)), matte({1, 0, 0})));
  place(s, single(prim(Shape::Sphere, {2.5, 0, 6}, Vec3(0.5)), matte({1, 0, 0})));
  const RenderSettings r = small();
  const glm::dvec2 nearP = project(s, r, {-1.2, 0, -0.5});
  const glm::dvec2 farP = project(s, r, {2.5, 0, 5.5});
  const Image clear = render(s, r);
  s.fog.density = 0.1;
  const Image foggy = render(s, r);
  auto gap = [&](const Rgb& c) { return glm::length(c - s.background); };
  const Rgb nearClear = at(clear, nearP), nearFog = at(foggy, nearP);
  const Rgb farClear = at(clear, farP), farFog = at(foggy, farP);
  EXPECT_LT(gap(nearFog), gap(nearClear));
  EXPECT_LT(gap(farFog), gap(farClear));
  // exp(-density * distance) of the difference is left.
  const double nearT = sphereSpan(pixelRay(s, r, nearP), {-1.2, 0, 0}, 0.5).in.t;
  EXPECT_NEAR(gap(nearFog) / gap(nearClear), std::exp(-0.1 * nearT), 1e-5);
  EXPECT_LT(gap(farFog) / gap(farClear), gap(nearFog) / gap(nearClear));
  // The background itself does not change.
  EXPECT_EQ(Rgb(pixelAt(clear, 0, 0)), Rgb(pixelAt(foggy, 0, 0)));
}

TEST(Tracer, TextureIsWrappedAroundASphere) {
  Scene s = baseScene();
  s.ambient = Rgb(1.0);
  s.lights.clear();
  Material m = matte({1, 1, 1}, "map");
  m.surface = 1;
  m.texture = std::string(CTL_TEST_DATA) + "/images/texture_red_blue.png";  // left red, right blue
  place(s, single(prim(Shape::Sphere, {0, 0, 0}, Vec3(1.0)), m));
  const RenderSettings r = small();
  const Image img = render(s, r);
  // Spherical mapping puts the image centre at the front (-z), its left on the left.
  const Rgb left = at(img, project(s, r, {-0.4, 0, -0.9}));
  const Rgb right = at(img, project(s, r, {0.4, 0, -0.9}));
  EXPECT_GT(left.r, 0.9);
  EXPECT_LT(left.b, 0.05);
  EXPECT_GT(right.b, 0.9);
  EXPECT_LT(right.r, 0.05);
}

TEST(Tracer, TextureTilesAPlane) {
  Scene s = groundScene();
  s.ambient = Rgb(1.0);
  s.lights.clear();
  Material m = matte({1, 1, 1}, "floor");
  m.texture = std::string(CTL_TEST_DATA) + "/images/texture_red_blue.png";
  s.models[0].solids[0].material = m;
  s.models[0].primitives[0].scale = tableVec(Vec3(2.0));  // tiles 2 units wide
  const RenderSettings r = small();
  const Image img = render(s, r);
  EXPECT_GT(at(img, project(s, r, {0.5, -1, 0.5})).r, 0.9);   // u = 0.25
  EXPECT_GT(at(img, project(s, r, {1.5, -1, 0.5})).b, 0.9);   // u = 0.75
  EXPECT_GT(at(img, project(s, r, {-1.5, -1, 0.5})).r, 0.9);  // next tile to the left
}

TEST(Tracer, MaterialOverridesRecolourAnInstance) {
  Scene s = baseScene();
  s.models.push_back(single(prim(Shape::Sphere, {0, 0, 0}, Vec3(0.8)), matte({1, 1, 1}, "skin")));
  s.instances.push_back(Instance{0, glm::translate(Mat4(1.0), Vec3(-1, 0, 0)), {}});
  s.instances.push_back(Instance{
      0, glm::translate(Mat4(1.0), Vec3(1, 0, 0)), {MaterialOverride{"skin", matte({1, 0, 0})}}});
  const RenderSettings r = small();
  const Image img = render(s, r);
  const Rgb plain = at(img, project(s, r, {-1, 0, -0.8}));
  const Rgb red = at(img, project(s, r, {1, 0, -0.8}));
  EXPECT_GT(plain.g, 0.5);
  EXPECT_TRUE(isRed(red));
}

TEST(Tracer, BadScenesAreReported) {
  Scene s = baseScene();
  s.instances.push_back(Instance{3, Mat4(1.0), {}});
  EXPECT_THROW(Tracer{s}, std::runtime_error);
  Scene bad = baseScene();
  Model m = single(prim(Shape::Sphere, {0, 0, 0}, Vec3(1.0)), matte({1, 1, 1}));
  m.solids[0].tree.nodes[0].primitive = 4;
  place(bad, m);
  try {
    Tracer t(bad);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("primitive 4"), std::string::npos) << e.what();
  }
  Scene missing = baseScene();
  Material tex = matte({1, 1, 1});
  tex.texture = "/nonexistent/texture.png";
  place(missing, single(prim(Shape::Sphere, {0, 0, 0}, Vec3(1.0)), tex));
  EXPECT_THROW(Tracer{missing}, std::runtime_error);
}

TEST(Tracer, EmptySceneIsBackground) {
  Scene s = baseScene();
  const Image img = render(s, small());
  for (std::size_t i = 0; i < img.rgb.size(); i += 3) EXPECT_EQ(img.rgb[i + 2], 1.0f);
}

// ---------------------------------------------------------------- Appendix A

// The robot head of Appendix A, primitive for primitive.
Scene robotHead() {
  Scene s;
  lookAt(s.camera, {0, 1, -6}, {0, 1, 0});            // VIEW, SCENE_CENTRE
  s.camera.lensAngle = lensAngleForScreen(1.0, 1.0);  // SCREEN 1.0 1.0 1.0
  s.background = {0, 0, 0};                           // BCOLOR 0 0 0
  s.fog.density = 0;                                  // FOG 0.0
  s.lights.push_back(lightAt({-8, 10, -21}));         // LT_TYPE 1
  Light infinite;                                     // LT_TYPE 0, LT_ORIGIN 0 10 -21
  infinite.type = LightType::Infinite;
  infinite.direction = -Vec3(0, 10, -21);
  s.lights.push_back(infinite);

  Material red = matte({1, 0, 0}, "red_metal");
  Material eyes = matte({0, 0, 0}, "black_eyes");
  Material cornea = matte({1, 1, 1}, "cornea");

  Model head;
  head.name = "robot head";
  auto sphere = [](Vec3 c, double r) { return prim(Shape::Sphere, c, Vec3(r)); };
  auto cube = [](Vec3 c, Vec3 sc) { return prim(Shape::Cube, c, sc); };
  head.primitives = {
      sphere({0, 1, 0}, 0.7),                      // 0 head
      sphere({0, 1, 0}, 0.675),                    // 1 head5
      cube({0, 1.8, 0}, Vec3(1.6)),                // 2 head2
      cube({0.95, 1.95, -1.4}, {1.8, 1.8, 2.0}),   // 3 head3
      cube({-0.95, 1.95, -1.4}, {1.8, 1.8, 2.0}),  // 4 head4
      sphere({0.25, 1.25, -0.5}, 0.075),           // 5 l_eye
      sphere({-0.25, 1.25, -0.5}, 0.075),          // 6 r_eye
  };
  // DISPLAY head2 * (head - head5) - head3 - head4   MADE_OF red_metal
  Solid shell;
  {
    CsgTree& t = shell.tree;
    const int hollow = csgCombine(t, CsgOp::Difference, csgLeaf(t, 0), csgLeaf(t, 1));
    const int cut = csgCombine(t, CsgOp::Intersection, csgLeaf(t, 2), hollow);
    const int visor = csgCombine(t, CsgOp::Difference, cut, csgLeaf(t, 3));
    csgCombine(t, CsgOp::Difference, visor, csgLeaf(t, 4));
  }
  shell.material = red;
  // DISPLAY head2 * head5   MADE_OF cornea
  Solid face;
  csgCombine(face.tree, CsgOp::Intersection, csgLeaf(face.tree, 2), csgLeaf(face.tree, 1));
  face.material = cornea;
  Solid left, right;
  csgLeaf(left.tree, 5);
  left.material = eyes;
  csgLeaf(right.tree, 6);
  right.material = eyes;
  head.solids = {shell, face, left, right};
  place(s, head);
  return s;
}

TEST(Tracer, AppendixARobotHeadHasTwoEyesInARedHead) {
  Scene s = robotHead();
  s.camera.lensAngle = 20;  // the thesis' 53° leaves the eyes a few pixels wide
  RenderSettings r;
  r.width = 160;
  r.height = 120;
  r.samplesPerAxis = 2;
  const Image img = render(s, r);
  // Where each eye shows: the part of the eye sphere outside the face sphere, centred
  // on the line from the head's centre through the eye's.
  for (double side : {-1.0, 1.0}) {
    const Vec3 eye(0.25 * side, 1.25, -0.5);
    const Vec3 cap = Vec3(0, 1, 0) + glm::normalize(eye - Vec3(0, 1, 0)) * 0.6736;
    const glm::dvec2 p = project(s, r, cap);
    const int ex = static_cast<int>(p.x), ey = static_cast<int>(p.y);
    const Rgb pupil(pixelAt(img, ex, ey));
    EXPECT_LT(std::max({pupil.r, pupil.g, pupil.b}), 0.05) << "eye at x=" << eye.x;
    // White face just below the eye.
    const Rgb below = at(img, project(s, r, cap + Vec3(0, -0.13, 0)));
    EXPECT_GT(std::min({below.r, below.g, below.b}), 0.3) << "face below eye at x=" << eye.x;
    // Red helmet on both sides of the eye along its row: outward the rim, inward the
    // strip between the eyes.
    bool redOut = false, redIn = false;
    for (int x = 0; x < r.width; ++x) {
      if (!isRed(Rgb(pixelAt(img, x, ey)))) continue;
      if ((x - ex) * side > 0) redOut = true;
      if ((x - ex) * side < 0) redIn = true;
    }
    EXPECT_TRUE(redOut && redIn) << "eye at x=" << eye.x;
  }
  // The red region spans the head and nothing below its cut (y < 1) is drawn.
  int red = 0;
  for (int y = 0; y < r.height; ++y)
    for (int x = 0; x < r.width; ++x) red += isRed(Rgb(pixelAt(img, x, y)));
  EXPECT_GT(red, 1000);
  EXPECT_EQ(Rgb(at(img, project(s, r, {0, 0.8, -0.7}))), Rgb(0.0));
  EXPECT_TRUE(isRed(at(img, project(s, r, {0, 1.6, -0.36}))));  // the top, in the middle strip
}

TEST(Tracer, AppendixARobotHeadAtThesisLens) {
  // 320 x 240, 2 x 2 samples, the thesis' own screen; written for inspection.
  const Scene s = robotHead();
  RenderSettings r;
  const auto start = std::chrono::steady_clock::now();
  const Image img = render(s, r);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  RecordProperty("render_ms", std::to_string(ms));
  std::printf("robot head 320x240, 4 samples/pixel: %.1f ms\n", ms);
  // Written for inspection; the file reads back as exactly the bytes meant.
  const auto out = std::filesystem::temp_directory_path() / "ctl_robot_head.png";
  const ImageIoResult written = writeImage(out, img);
  ASSERT_TRUE(written.ok) << written.error;
  std::printf("written to %s\n", out.c_str());
  const std::optional<Image> back = readImage(out);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(toSrgb8(*back), toSrgb8(img));
  const glm::dvec2 eye = project(s, r, {0.275, 1.275, -0.55});
  EXPECT_LT(lum(at(img, eye)), 0.1);
}

// ---------------------------------------------------------------- determinism

Scene busyScene() {
  Scene s = robotHead();
  Material mirror = matte({0.9, 0.9, 0.9}, "mirror");
  mirror.mirror = 0.6;
  mirror.reflection = 0.5;
  place(s, single(prim(Shape::Torus, {1.4, 1, 0.5}, Vec3(0.5), {60, 0, 20}), mirror));
  Material glass = matte({0.8, 1, 0.8}, "glass");
  glass.translucency = 0.9;
  glass.surface = 0.1;
  glass.refraction = 1.4;
  glass.attenRate = 0.3;
  place(s, single(prim(Shape::Cone, {-1.4, 0.8, -0.5}, {0.5, 1, 0.5}), glass));
  Material floor = matte({1, 1, 1}, "floor");
  floor.texture = std::string(CTL_TEST_DATA) + "/images/texture_red_blue.png";
  place(s, single(prim(Shape::Plane, {0, 0.2, 0}, Vec3(1.0)), floor));
  s.fog.density = 0.02;
  return s;
}

TEST(Tracer, SameImageWhateverTheThreadCount) {
  const Scene s = busyScene();
  RenderSettings r = small(2);
  r.tileSize = 8;
  const Tracer tracer(s);
  Image one, two;
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
    one = tracer.render(r);
  }
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 2);
    two = tracer.render(r);
  }
  ASSERT_EQ(one.rgb.size(), two.rgb.size());
  EXPECT_EQ(0, std::memcmp(one.rgb.data(), two.rgb.data(), one.rgb.size() * sizeof(float)));
  // And from a freshly built scene.
  const Image again = render(s, r);
  EXPECT_EQ(0, std::memcmp(one.rgb.data(), again.rgb.data(), one.rgb.size() * sizeof(float)));
}

TEST(Tracer, SeedChangesOnlyTheJitter) {
  const Scene s = busyScene();
  RenderSettings a = small(3), b = small(3);
  b.seed = a.seed + 1;
  const Image ia = render(s, a), ib = render(s, b);
  double diff = 0;
  for (std::size_t i = 0; i < ia.rgb.size(); ++i) diff += std::abs(ia.rgb[i] - ib.rgb[i]);
  EXPECT_GT(diff, 0.0);                   // a different pattern
  EXPECT_LT(diff / ia.rgb.size(), 0.02);  // of the same picture
}

// A part that is one primitive is met straight from its shape (tracer.cpp,
// primitiveFirstSpan); the same primitive as `p * p` is a CSG part, met through its tree
// (evaluateCsg). The two scenes must give the same colour, bit for bit, on every ray:
// random rays from anywhere (inside solids too), rays along the axes, rays through the
// glass (refracted rays start inside it: the whole-solid path), shadow rays, mirror
// rays, and ties: two coincident spheres in two solids (the lower solid wins) and a cube
// united with itself turned a quarter (equal entries: the left part wins; its normal's
// bits differ from the right one's).
Scene oneOfEachShape(bool asTrees) {
  Scene s;
  s.camera.position = {0, 2, -7};
  lookAt(s.camera, {0, 2, -7}, {0, 0, 0});
  s.background = {0.2, 0.3, 0.4};
  s.lights.push_back(lightAt({-3, 6, -5}));
  s.lights.push_back(lightAt({4, 3, -2}));
  auto add = [&](std::vector<Primitive> parts, Material m) {
    Model model;
    Solid solid;
    int root = -1;
    for (const Primitive& p : parts) {
      const int i = static_cast<int>(model.primitives.size());
      model.primitives.push_back(p);
      int node = csgLeaf(solid.tree, i);
      if (asTrees) node = csgCombine(solid.tree, CsgOp::Intersection, node, csgLeaf(solid.tree, i));
      root = root < 0 ? node : csgCombine(solid.tree, CsgOp::Union, root, node);
    }
    solid.material = std::move(m);
    model.solids.push_back(std::move(solid));
    place(s, std::move(model));
  };
  Material mirror = matte({0.9, 0.9, 0.9}, "mirror");
  mirror.mirror = 0.5;
  mirror.reflection = 0.5;
  Material glass = matte({0.8, 1, 0.8}, "glass");
  glass.translucency = 0.9;
  glass.surface = 0.1;
  glass.refraction = 1.4;
  glass.attenRate = 0.3;
  add({prim(Shape::Plane, {0, -1, 0}, Vec3(1.0))}, matte({1, 1, 1}));
  add({prim(Shape::Sphere, {0, 0, 0}, Vec3(0.8))}, mirror);
  add({prim(Shape::Ellipsoid, {2, 0.2, 1}, {0.5, 1, 0.3}, {10, 20, 30})}, matte({1, 0, 0}));
  add({prim(Shape::Cube, {-2, 0, 1}, Vec3(1.0), {20, 30, 0})}, matte({0, 1, 0}));
  add({prim(Shape::Cylinder, {0, 0, 2.5}, {0.5, 1.2, 0.5}, {0, 0, 25})}, matte({1, 1, 0}));
  add({prim(Shape::Cone, {2, 0, -1.5}, {0.6, 1.4, 0.6})}, matte({0, 1, 1}));
  add({prim(Shape::Torus, {-2, 0.5, -1.5}, Vec3(0.7), {40, 0, 0})}, mirror);
  add({prim(Shape::Sphere, {0, 1.8, -1.5}, Vec3(0.5))}, glass);
  add({prim(Shape::Sphere, {3.5, 0, 2.5}, Vec3(0.6))}, matte({1, 0, 0}));  // coincident:
  add({prim(Shape::Sphere, {3.5, 0, 2.5}, Vec3(0.6))}, matte({0, 0, 1}));  // never seen
  add({prim(Shape::Cube, {-3.5, 0, 2.5}, Vec3(1.0)),
       prim(Shape::Cube, {-3.5, 0, 2.5}, Vec3(1.0), {0, 90, 0})},
      matte({1, 0.5, 0}));
  return s;
}

TEST(Tracer, OnePrimitivePartsMeetRaysAsTheirTreesDoBitForBit) {
  const Tracer direct(oneOfEachShape(false)), trees(oneOfEachShape(true));
  RenderSettings r = small(2);
  const Image a = direct.render(r), b = trees.render(r);
  ASSERT_EQ(a.rgb.size(), b.rgb.size());
  EXPECT_EQ(0, std::memcmp(a.rgb.data(), b.rgb.data(), a.rgb.size() * sizeof(float)));

  std::mt19937_64 random(11);
  std::uniform_real_distribution<double> x(-4.5, 4.5), y(-0.9, 3.0), z(-3.0, 4.0), unit(-1, 1);
  std::vector<Ray> rays;
  for (const Vec3 axis : {Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)})
    for (const Vec3 from : {Vec3(0, 0.2, -6), Vec3(-2, 0, 1), Vec3(3.5, 0, 2.5), Vec3(0, 5, 0)})
      for (const double sign : {1.0, -1.0}) rays.push_back({from, sign * axis});
  rays.push_back({{3.5, 3, 2.5}, {0, -1, 0}});   // straight down onto the coincident spheres
  rays.push_back({{-3.5, 3, 2.5}, {0, -1, 0}});  // onto the cube united with itself
  rays.push_back({{-6, 0.2, 2.5}, {1, 0, 0}});
  for (int i = 0; i < 3000; ++i)
    rays.push_back({{x(random), y(random), z(random)}, {unit(random), unit(random), unit(random)}});
  int differ = 0, background = 0;
  for (const Ray& ray : rays) {
    if (glm::length(ray.direction) == 0.0) continue;
    const Rgb p = direct.trace(ray, r), q = trees.trace(ray, r);
    if (!(p == q)) ++differ;
    if (p == Rgb(0.2, 0.3, 0.4)) ++background;
  }
  EXPECT_EQ(differ, 0);
  EXPECT_LT(background, static_cast<int>(rays.size()) / 2);  // most rays meet something
  // The ties went the documented way: the lower of the coincident spheres is seen.
  const Rgb top = direct.trace({{3.5, 3, 2.5}, {0, -1, 0}}, r);
  EXPECT_GT(top.r, 0.2);
  EXPECT_LT(top.b, 0.5 * top.r);
}

TEST(Tracer, APlaneThatShadowsAnswersAsThroughEmbree) {
  // Shadow rays ask the opaque one-plane parts directly, not through Embree (tracer.cpp,
  // opaquePlanes). A wall (the half-space x >= 2.5) holds the second light: every shadow
  // ray toward it is stopped by the plane, so the picture is the one without that light,
  // and the same bits as the wall as a tree (p * p), which Embree calls back.
  const auto scene = [](bool asTree, bool secondLight) {
    Scene s;
    s.camera.position = {0, 1, -6};
    lookAt(s.camera, {0, 1, -6}, {0, 0, 0});
    s.background = {0.2, 0.3, 0.4};
    s.lights.push_back(lightAt({-3, 6, -5}));
    if (secondLight) s.lights.push_back(lightAt({4, 3, -2}));
    place(s, single(prim(Shape::Plane, {0, -1, 0}, Vec3(1.0)), matte({1, 1, 1})));
    place(s, single(prim(Shape::Sphere, {0, 0, 0}, Vec3(0.8)), matte({1, 0.5, 0.2})));
    const Primitive wall = prim(Shape::Plane, {2.5, 0, 0}, Vec3(1.0), {0, 0, 90});
    if (asTree)
      place(s, combined(wall, CsgOp::Intersection, wall, matte({0, 1, 0})));
    else
      place(s, single(wall, matte({0, 1, 0})));
    return s;
  };
  const RenderSettings r = small(2);
  const Image direct = Tracer(scene(false, true)).render(r);
  const Image tree = Tracer(scene(true, true)).render(r);
  const Image unlit = Tracer(scene(false, false)).render(r);
  EXPECT_EQ(direct.rgb, tree.rgb);
  EXPECT_EQ(direct.rgb, unlit.rgb);
  // And the light does reach the ball without the wall's plane in the way.
  Scene open = scene(false, true);
  open.instances.pop_back();
  EXPECT_NE(Tracer(open).render(r).rgb, direct.rgb);
}

TEST(Tracer, ACrossingTriedAfterTheNearestLeavesItsNormal) {
  // The Embree callbacks write each part's first span to a scratch slot and keep the
  // nearest crossing by flipping slots (tracer.cpp, QueryContext::found): a part tried
  // after the nearest one, whose box the ray enters before that crossing but whose own
  // crossing lies beyond it, must not overwrite the nearest crossing's normal or leaf.
  // A small ball in the corner of a large ball's box, in front of the large ball, each
  // its own solid of one model: the rays that meet it see what they see without the
  // large ball, whichever of the two Embree calls back first.
  const auto scene = [](bool large) {
    Scene s = baseScene();
    s.lights = {lightAt({0, 0, -5})};  // at the camera: nothing shadows what it sees
    Model model;
    model.primitives.push_back(prim(Shape::Sphere, {1.42, 1.42, 1.32}, Vec3(0.1)));
    if (large) model.primitives.push_back(prim(Shape::Sphere, {0, 0, 4}, Vec3(3.0)));
    for (int i = 0; i < static_cast<int>(model.primitives.size()); ++i) {
      Solid solid;
      csgLeaf(solid.tree, i);
      solid.material = matte({1, 0.5, 0.2});
      solid.material.reflection = 0.5;
      model.solids.push_back(std::move(solid));
    }
    place(s, std::move(model));
    return s;
  };
  const Tracer both(scene(true)), alone(scene(false));
  const RenderSettings r = small();
  const Vec3 centre(1.42, 1.42, 1.32), camera(0, 0, -5);
  int seen = 0;
  for (const Vec3 offset : {Vec3(0.0), Vec3(0.05, 0, 0), Vec3(0, 0.05, 0), Vec3(-0.05, -0.05, 0),
                            Vec3(0.07, 0.02, 0), Vec3(-0.02, 0.07, 0)}) {
    const Ray ray{camera, glm::normalize(centre + offset - camera)};
    // The large ball is met too, beyond the small one.
    ASSERT_GT(sphereSpan(ray, {0, 0, 4}, 3.0).in.t, sphereSpan(ray, centre, 0.1).in.t);
    const Rgb a = both.trace(ray, r), b = alone.trace(ray, r);
    EXPECT_EQ(a, b);
    if (!isBackground(b)) ++seen;
  }
  EXPECT_EQ(seen, 6);
}

// A pixel's camera rays go through Embree as packets (rtcIntersect4); each must get what
// it gets alone: the same picture, rays and validities, bit for bit, however the samples
// fall into packets (4, then 4, 4, 1 for 3 × 3, and runs of 16 for 5 × 5; one-ray passes
// in runs of four pixels), adaptive or not, with a camera inside a solid, and with
// watched boxes lowering validities.
TEST(Tracer, APixelsCameraRaysInPacketsAreEachAsAlone) {
  Scene inside = lensScene(1.5, 0.2);
  inside.camera.position = {0.1, 0.05, -0.3};  // in the glass sphere
  const Scene scenes[] = {busyScene(), oneOfEachShape(false), oneOfEachShape(true), inside};
  Watch watch;
  watch.horizon = 9;
  watch.boxes.push_back({Aabb{Vec3(-1.5, 0.0, -1.0), Vec3(-0.5, 2.0, 0.0)}, 3});
  watch.boxes.push_back({Aabb{Vec3(0.5, -1.0, -2.0), Vec3(3.0, 3.0, 3.0)}, 6});
  for (const Scene& s : scenes) {
    const Tracer tracer(s, watch);
    for (const int n : {1, 2, 3, 5}) {
      for (const bool adaptive : {false, true}) {
        RenderSettings r = small(n);
        r.adaptive = adaptive;
        r.adaptiveThreshold = 0.05;
        RenderStats withPackets, alone;
        ReusableFrame keptWith, keptAlone;
        const Image a = tracer.render(r, &withPackets, &keptWith, 0);
        r.packets = false;
        const Image b = tracer.render(r, &alone, &keptAlone, 0);
        SCOPED_TRACE(testing::Message() << "n " << n << (adaptive ? " adaptive" : ""));
        ASSERT_EQ(a.rgb.size(), b.rgb.size());
        EXPECT_EQ(0, std::memcmp(a.rgb.data(), b.rgb.data(), a.rgb.size() * sizeof(float)));
        EXPECT_EQ(withPackets.rays, alone.rays);
        EXPECT_EQ(keptWith.validThrough, keptAlone.validThrough);
        EXPECT_NE(std::count(keptWith.validThrough.begin(), keptWith.validThrough.end(), 9),
                  static_cast<long>(keptWith.validThrough.size()));
      }
    }
  }
}

// A shadow ray leaving a convex primitive it entered does not ask that primitive again
// (tracer.cpp, selfPart); but one leaving a torus, or the inside of a solid the camera
// is in (a crossing of the whole tree, which names no part), still meets its own solid.
TEST(Tracer, ShadowRaysStillMeetTheirOwnSolidWhereTheyCan) {
  const RenderSettings r = small();
  const Material white = matte({1, 1, 1});
  const auto ambientOnly = [&](const Scene& s) { return s.ambient * white.surface * Rgb(1.0); };
  {
    // Inside an opaque sphere, lit from outside: its inner wall is in its own shadow.
    Scene s = baseScene();
    s.lights = {lightAt({0, 0, -10})};
    place(s, single(prim(Shape::Sphere, {0, 0, 0}, Vec3(2.0)), white));
    const Tracer tracer(s);
    EXPECT_EQ(tracer.trace(Ray{{0, 0, 0}, {0, 0, 1}}, r), ambientOnly(s));
    // Its outside, facing the light, is lit.
    EXPECT_GT(lum(tracer.trace(Ray{{0, 0, -5}, {0, 0, 1}}, r)), lum(ambientOnly(s)) + 0.5);
  }
  {
    // A torus's inner wall, lit through the hole: the far side of the ring shadows it.
    Scene s = baseScene();
    s.lights = {lightAt({10, 0, 0})};
    place(s, single(prim(Shape::Torus, {0, 0, 0}, Vec3(1.0)), white));
    const Tracer tracer(s);
    EXPECT_EQ(tracer.trace(Ray{{0, 0, 0}, {-1, 0, 0}}, r), ambientOnly(s));
    // With the light on its side, the same wall is lit.
    s.lights = {lightAt({0, 0, 0.1})};
    EXPECT_GT(lum(Tracer(s).trace(Ray{{0, 0, 0}, {-1, 0, 0}}, r)), lum(ambientOnly(s)) + 0.5);
  }
}

}  // namespace
}  // namespace ctl::runtime
