// What the frames of one render job share (issue 11: build once per job where it is
// free): one Embree device, and each texture file read once. Every frame of a job —
// traced, or copying pixels from an earlier one (frame_reuse.h) — so sees the same
// texture, even when its file is rewritten while the job runs; the next job reads it
// again.
#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "runtime/image/image.h"

struct RTCDeviceTy;

namespace ctl::runtime {

class TraceResources {
 public:
  // Throws std::runtime_error when Embree cannot make a device.
  TraceResources();
  ~TraceResources();
  TraceResources(const TraceResources&) = delete;
  TraceResources& operator=(const TraceResources&) = delete;

  RTCDeviceTy* device() const { return device_; }

  // The picture in `file`, read the first time it is asked for; null with *error set when
  // it cannot be read (not remembered: a later frame tries again). Thread-safe.
  std::shared_ptr<const Image> texture(const std::string& file, std::string* error);

  // Embree's messages for this device since the last call, "; "-separated. Thread-safe.
  std::string takeEmbreeMessages();

 private:
  RTCDeviceTy* device_ = nullptr;
  std::mutex mutex_;
  std::map<std::string, std::shared_ptr<const Image>> textures_;
  std::string messages_;
};

}  // namespace ctl::runtime
