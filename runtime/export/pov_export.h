// The scene as POV-Ray 3.7 scene description (docs/export.md): the models as POV-Ray CSG
// (each primitive and operator maps one to one, placed by the same matrices the tracer
// uses), the materials as textures and interiors, the lights, the camera of each frame's
// shot, and the animation as a #switch on the frame number. The .ini renders the exported
// frames: `povray NAME.ini`. POV-Ray is left-handed with y up, like Controller, so points
// and matrices are written unchanged.
#pragma once

#include <string>
#include <vector>

#include "runtime/export/export_scene.h"

namespace ctl::runtime {

struct PovFiles {
  std::string pov, ini;
};

// `povName`: the .pov's file name as the .ini names it; `imageStem`: the frames' file name
// before the frame number POV-Ray appends. Appends what POV-Ray cannot carry to `warnings`.
PovFiles writePov(const ExportScene& scene, const std::string& povName,
                  const std::string& imageStem, std::vector<ExportWarning>& warnings);

}  // namespace ctl::runtime
