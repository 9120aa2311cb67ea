#include "runtime/trace/trace_resources.h"

#include <embree3/rtcore.h>
#include <fmt/format.h>

#include <optional>
#include <stdexcept>
#include <utility>

#include "runtime/image/image_io.h"

namespace ctl::runtime {

TraceResources::TraceResources() : device_(rtcNewDevice(nullptr)) {
  if (!device_)
    throw std::runtime_error(fmt::format("Embree: cannot create a device (error {})",
                                         static_cast<int>(rtcGetDeviceError(nullptr))));
  rtcSetDeviceErrorFunction(
      device_,
      [](void* self, RTCError code, const char* message) {
        auto& r = *static_cast<TraceResources*>(self);
        const std::lock_guard lock(r.mutex_);
        if (!r.messages_.empty()) r.messages_ += "; ";
        r.messages_ +=
            fmt::format("Embree error {}: {}", static_cast<int>(code), message ? message : "");
      },
      this);
}

TraceResources::~TraceResources() {
  rtcReleaseDevice(device_);
}

std::string TraceResources::takeEmbreeMessages() {
  const std::lock_guard lock(mutex_);
  return std::exchange(messages_, {});
}

std::shared_ptr<const Image> TraceResources::texture(const std::string& file, std::string* error) {
  {
    const std::lock_guard lock(mutex_);
    if (auto it = textures_.find(file); it != textures_.end()) return it->second;
  }
  // Read outside the lock: another thread may read the same file meanwhile, and the
  // first one stored is what every frame gets.
  std::optional<Image> image = readImage(file, error, kMaxTexturePixels);
  if (!image) return nullptr;
  auto read = std::make_shared<const Image>(std::move(*image));
  const std::lock_guard lock(mutex_);
  return textures_.try_emplace(file, std::move(read)).first->second;
}

}  // namespace ctl::runtime
