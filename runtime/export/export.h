// `ctl export`'s core (docs/export.md): an animation table's frames as the files of one
// interchange format, in memory; the caller writes them (each atomically).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "runtime/export/export_scene.h"

namespace ctl::runtime {

enum class ExportFormat { gltf, glb, usda, pov };

// "gltf", "glb", "usda" or "pov"; nothing for another word.
std::optional<ExportFormat> exportFormatNamed(const std::string& word);
// The format an output path's extension names (.gltf, .glb, .usda, .pov).
std::optional<ExportFormat> exportFormatOfPath(const std::string& path);

struct ExportFile {
  std::string path;
  std::string bytes;
};

// The files for `output` (its extension is the format's: a.gltf + a.bin, a.pov + a.ini).
// Appends to `warnings` what the format cannot carry, naming the object and property.
// Throws std::runtime_error when the scene cannot be written (a CSG solid the geometry
// library cannot resolve, say).
std::vector<ExportFile> exportFiles(const ExportScene& scene, ExportFormat format,
                                    const std::string& output,
                                    std::vector<ExportWarning>& warnings);

}  // namespace ctl::runtime
