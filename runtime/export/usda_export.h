// The scene as USD text, .usda (docs/export.md): a Y-up stage at the scene's frame rate
// (timeCodesPerSecond, time code = frame number), metersPerUnit stated, every cast member,
// camera and light a prim with a time-sampled xformOp:transform, cue/cut and pose cycles
// as time-sampled visibility, the models as Meshes (each CSG solid one closed mesh,
// solid_mesh.h) bound to UsdPreviewSurface materials, a UsdGeomCamera with its focal
// length from the lens angle (36 mm horizontal aperture), and UsdLux lights. USD is
// right-handed: z is negated and triangles wind the other way, as for glTF.
#pragma once

#include <string>
#include <vector>

#include "runtime/export/export_scene.h"

namespace ctl::runtime {

// Set units per metre are not in the table: the stage says 1 unit = `metersPerUnit` m.
std::string writeUsda(const ExportScene& scene, std::vector<ExportWarning>& warnings,
                      double metersPerUnit = 1.0);

}  // namespace ctl::runtime
