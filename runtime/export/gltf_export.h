// The scene as glTF 2.0 (docs/export.md), written with tinygltf: every cast member, camera
// and light a node, the set's models nodes of their own; the models as meshes (each CSG
// solid one closed mesh, solid_mesh.h) with PBR metallic-roughness materials
// (KHR_materials_transmission, KHR_materials_ior); lights by KHR_lights_punctual; motion
// as one animation sampled at every frame (LINEAR: exact at the frames), pose cycles and
// cue/cut as STEP scale 0/1 of each pose's node, keyed colour, zoom and light intensity
// by KHR_animation_pointer. Controller is left-handed with y up, glTF right-handed with
// y up: z is negated, and triangles wind the other way.
#pragma once

#include <string>
#include <vector>

#include "runtime/export/export_scene.h"

namespace ctl::runtime {

struct GltfFiles {
  std::string main;  // .gltf (JSON) or .glb
  std::string bin;   // .gltf: the buffer, named `binName` in the JSON; empty for .glb
};

// Animation times are frame / fps, so that an importer at the scene's fps puts the
// table's frame f at its frame f.
GltfFiles writeGltf(const ExportScene& scene, bool binary, const std::string& binName,
                    std::vector<ExportWarning>& warnings);

}  // namespace ctl::runtime
