#include "runtime/image/codec.h"

#include <dlfcn.h>
#include <fmt/format.h>

#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

namespace ctl::runtime {
namespace {

struct Loaded {
  const ImageCodec* codec = nullptr;
  std::string error;
};

// The module is looked for where this build put it, then where `cmake --install` puts it
// (PREFIX/lib/ctl/, beside PREFIX/bin/ctl), then beside the program (a copied ctl).
std::vector<std::string> candidates() {
  std::vector<std::string> paths{CTL_CODEC_PATH};
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const std::filesystem::path name = std::filesystem::path(CTL_CODEC_PATH).filename();
    for (const std::filesystem::path& p :
         {self.parent_path().parent_path() / "lib" / "ctl" / name, self.parent_path() / name})
      if (p.string() != paths.front()) paths.push_back(p.string());
  }
  return paths;
}

Loaded load() {
  Loaded loaded;
  std::string tried;
  for (const std::string& path : candidates()) {
    void* module = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!module) {
      const char* why = dlerror();
      tried += fmt::format("{}'{}': {}", tried.empty() ? "" : "; ", path, why ? why : "not loaded");
      continue;
    }
    using Entry = const ImageCodec* (*)();
    auto entry = reinterpret_cast<Entry>(dlsym(module, "ctl_image_codec"));
    const ImageCodec* codec = entry ? entry() : nullptr;
    if (!codec || codec->abi != kCodecAbi) {
      tried += fmt::format("{}'{}': not this build's image codec", tried.empty() ? "" : "; ", path);
      dlclose(module);
      continue;
    }
    loaded.codec = codec;  // the module stays loaded for the life of the process
    return loaded;
  }
  loaded.error = fmt::format(
      "cannot load the image codec (OpenImageIO) that reads and writes images: {}", tried);
  return loaded;
}

}  // namespace

const ImageCodec* imageCodec(std::string& error) {
  // Loaded once: the process has one copy of a module however often dlopen is asked, so
  // the answer is kept rather than looked up again for every frame.
  static const Loaded loaded = load();
  if (!loaded.codec) error = loaded.error;
  return loaded.codec;
}

}  // namespace ctl::runtime
