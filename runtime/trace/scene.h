// The runtime's description of one frame to ray trace: plain data, filled by whoever
// turns an animation table (or an Appendix A model file) into a frame. Nothing here
// knows about Embree; runtime/trace/tracer.h renders a Scene.
//
// World conventions (SPEC §3): left-handed coordinates, y up, the ground plane is xz.
// Lengths are set units, angles are degrees, colours are linear RGB (1 = full).
//
// Unit primitives (SPEC §12, Appendix A). A primitive is defined in its own unit space,
// then scaled (per axis), rotated and moved to its centre — see Primitive. Round sizes
// are radii, straight sizes are lengths, so at scale 1:
//
//   sphere     radius 1 about the origin                 (scale s: radius s)
//   ellipsoid  the unit sphere; its scale gives the three semi-axes
//   cube       [-0.5, 0.5]^3, edge 1                     (scale s: edge s)
//   cylinder   axis y, radius 1, y in [-0.5, 0.5] (height 1), capped
//   cone       axis y, base radius 1 at y = -0.5, apex at y = +0.5 (height 1), capped
//   torus      in the xz plane about the y axis, ring radius 1 (centre of the tube),
//              tube radius Primitive::tube (default 0.25)
//   plane      the half-space y <= 0 (a solid, so it works in CSG); its surface is the
//              xz plane with normal +y; scale only sizes its texture tiles
//
// The cube is the one whose scale is an edge length: Appendix A's robot head
// (`head2 * (head - head5) - head3 - head4`) only comes out as a head — a red helmet
// with a visor opening showing a white face and two black eyes — if `CUBE ... SCALE 1.6`
// is 1.6 across and `SPHERE ... SCALE 0.7` has radius 0.7. tracer_test.cpp renders it.
#pragma once

#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "table/csg.h"
#include "table/light.h"
#include "table/material.h"
#include "table/shape.h"

namespace ctl::runtime {

using Vec3 = glm::dvec3;
using Rgb = glm::dvec3;
using Mat4 = glm::dmat4;

// The shared terms are the table's (table/); the runtime adds what only it needs.
using table::CsgNode;
using table::CsgOp;
using table::CsgTree;
using table::LightType;
using table::Primitive;  // see table/shape.h for its model-from-unit transform
using table::Shape;

// A table vector (x, y, z or r, g, b) as the runtime computes with it.
inline Vec3 vec(const table::Vec3& v) {
  return {v[0], v[1], v[2]};
}
// And back: a runtime vector as the table's (for scenes built in code).
inline table::Vec3 tableVec(const Vec3& v) {
  return {v.x, v.y, v.z};
}

// How a texture image is wrapped around the primitive it is found on.
enum class TextureMapping {
  automatic,  // planar on a plane, spherical on everything else
  spherical,  // longitude/latitude about the primitive's centre; image centre faces -z
  planar,     // plane: the image tiles the xz plane, one tile per unit of local space;
              // others: the image is projected along local z onto the unit bounds
};

// The table's material, and how the tracer shades it beyond what the table says.
struct Material : table::Material {
  double shininess = 20.0;  // Phong exponent of the highlight (Appendix A has none)
  TextureMapping mapping = TextureMapping::automatic;
  bool operator==(const Material&) const = default;
};

// One `DISPLAY expr MADE_OF material` line: a CSG tree and what it is made of.
struct Solid {
  CsgTree tree;
  Material material;
  bool operator==(const Solid&) const = default;
};

// A model (a set's static model, or one pose of a cast member): primitives shared by
// its solids' trees.
struct Model {
  std::string name;
  std::vector<Primitive> primitives;
  std::vector<Solid> solids;
  bool operator==(const Model&) const = default;
};

// A cast member's colour scheme: every solid whose material is named `material` is
// rendered with `replacement` instead.
struct MaterialOverride {
  std::string material;
  Material replacement;
  bool operator==(const MaterialOverride&) const = default;
};

// A model placed in the world. The same model may be placed many times.
struct Instance {
  int model = 0;        // index into Scene::models
  Mat4 transform{1.0};  // world-from-model (SPEC §4: scale, heading/tilt, translate)
  std::vector<MaterialOverride> overrides;
  bool operator==(const Instance&) const = default;
};

// Light intensity is in [0,1]; there is no fall-off with distance (the thesis' lights
// sit tens of units away and are meant at full strength).
struct Light {
  LightType type = LightType::Point;
  Vec3 origin{0.0};                // point and spot lights
  Vec3 direction{0.0, -1.0, 0.0};  // the way the light travels: infinite lights and spot
                                   // axes (Appendix A's infinite LT_ORIGIN o is -o here)
  Rgb colour{1.0, 1.0, 1.0};
  double intensity = 1.0;
  double spotAngle = 30.0;    // spot: full cone angle, degrees
  double spotSoftness = 0.1;  // spot: the outer fraction of the half-angle that fades out
  bool operator==(const Light&) const = default;
};

// The viewer (SPEC §3, §12). At heading θ and tilt 0 the view direction is
// (sin θ, 0, cos θ): θ = 0 looks along +z, positive turns toward +x (clockwise seen
// from above). Positive tilt looks up. The lens angle is the horizontal field of view.
// Positive screen rotation rolls the camera clockwise as seen from behind it, so the
// picture turns anticlockwise. camera.h turns a Camera into rays.
struct Camera {
  Vec3 position{0.0};
  double heading = 0.0;
  double tilt = 0.0;
  double lensAngle = 45.0;      // degrees, 10..170
  double screenRotation = 0.0;  // degrees
  double aspect = 0.0;          // screen width / height; 0: the image's width / height
  bool operator==(const Camera&) const = default;
};

// Exponential fog: a ray's colour c after distance d becomes
//   f c + (1 - f) background, f = exp(-density d).
struct Fog {
  double density = 0.0;  // per set unit; Appendix A's FOG
  bool operator==(const Fog&) const = default;
};

struct Scene {
  Camera camera;
  std::vector<Light> lights;
  std::vector<Model> models;
  std::vector<Instance> instances;
  Rgb background{0.0};  // BCOLOR: also the fog colour
  Rgb ambient{0.1};     // ambient light, times a material's colour and surface
  Fog fog;
};

}  // namespace ctl::runtime
