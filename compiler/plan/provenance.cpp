#include "compiler/plan/provenance.h"

#include <fmt/format.h>

#include <filesystem>

namespace ctl {

const Origin* Provenance::find(int object, const std::string& param, int frame) const {
  auto o = objects.find(object);
  if (o == objects.end()) return nullptr;
  auto p = o->second.find(param);
  if (p == o->second.end()) return nullptr;
  int i = frame - firstFrame;
  if (i < 0 || i >= int(p->second.size())) return nullptr;
  return &p->second[size_t(i)];
}

const char* sourceName(Source s) {
  switch (s) {
    case Source::Default:
      return "default";
    case Source::Declared:
      return "declared";
    case Source::Keyed:
      return "keyed";
    case Source::Interpolated:
      return "interpolated";
    case Source::Held:
      return "held";
    case Source::Path:
      return "path";
    case Source::Computed:
      return "computed";
    case Source::Table:
      return "table";
  }
  return "default";
}

const char* startName(Start s) {
  switch (s) {
    case Start::None:
      return "none";
    case Start::Explicit:
      return "explicit";
    case Start::Existing:
      return "existing";
    case Start::Preceding:
      return "preceding";
    case Start::Declared:
      return "declared";
    case Start::Default:
      return "default";
  }
  return "none";
}

std::string location(const SourceRange& r) {
  if (!r.valid()) return "";
  // The file as the user named it, without folders: read-outs stay the same wherever run.
  return fmt::format("{}:{}", std::filesystem::path(r.file->path).filename().string(), r.line);
}

std::string describe(const Origin& o) {
  std::string out = sourceName(o.source);
  if (!o.detail.empty()) out += fmt::format(" ({})", o.detail);
  if (o.at.valid()) {
    const char* by = o.source == Source::Interpolated || o.source == Source::Keyed ? "by"
                     : o.source == Source::Held                                    ? "from"
                                                                                   : "at";
    out += fmt::format(" {} {}", by, location(o.at));
  }
  switch (o.start) {
    case Start::None:
      break;
    case Start::Explicit:
      out += "; start value: its own";
      break;
    case Start::Existing:
      out += fmt::format("; start value: the existing value at frame {} ({})", o.startFrame,
                         location(o.startAt));
      break;
    case Start::Preceding:
      out += fmt::format("; start value: the nearest preceding key, frame {} ({})", o.startFrame,
                         location(o.startAt));
      break;
    case Start::Declared:
      out += fmt::format("; start value: the declared value ({})", location(o.startAt));
      break;
    case Start::Default:
      out += "; start value: the default";
      break;
  }
  for (const auto& e : o.effects) out += fmt::format("; + {} ({})", e.what, location(e.at));
  return out;
}

}  // namespace ctl
