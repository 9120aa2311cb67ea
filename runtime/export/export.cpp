#include "runtime/export/export.h"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "runtime/export/gltf_export.h"
#include "runtime/export/pov_export.h"
#include "runtime/export/usda_export.h"

namespace ctl::runtime {

std::optional<ExportFormat> exportFormatNamed(const std::string& word) {
  if (word == "gltf") return ExportFormat::gltf;
  if (word == "glb") return ExportFormat::glb;
  if (word == "usda") return ExportFormat::usda;
  if (word == "pov") return ExportFormat::pov;
  return std::nullopt;
}

std::optional<ExportFormat> exportFormatOfPath(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  if (ext.empty()) return std::nullopt;
  return exportFormatNamed(ext.substr(1));
}

std::vector<ExportFile> exportFiles(const ExportScene& scene, ExportFormat format,
                                    const std::string& output,
                                    std::vector<ExportWarning>& warnings) {
  const std::filesystem::path out(output);
  const std::string stem = out.stem().string();
  auto beside = [&](const std::string& ext) { return (out.parent_path() / (stem + ext)).string(); };
  switch (format) {
    case ExportFormat::pov: {
      PovFiles f = writePov(scene, stem + ".pov", stem + "_", warnings);
      return {{beside(".pov"), std::move(f.pov)}, {beside(".ini"), std::move(f.ini)}};
    }
    case ExportFormat::gltf: {
      GltfFiles f = writeGltf(scene, false, stem + ".bin", warnings);
      return {{beside(".gltf"), std::move(f.main)}, {beside(".bin"), std::move(f.bin)}};
    }
    case ExportFormat::glb:
      return {{beside(".glb"), writeGltf(scene, true, "", warnings).main}};
    case ExportFormat::usda:
      return {{beside(".usda"), writeUsda(scene, warnings)}};
  }
  return {};
}

}  // namespace ctl::runtime
