// ctl info FILE|TABLE: the summary of an animation (§4.5, Fig 4.10): the set, scene
// number, frame range, each camera with its first and last frame (and where it is
// live), each cast member with its code, name, cue and cut, each light, the shot list.
// Everything comes from the table, so a script and the table it compiles to agree.
#include <fmt/format.h>

#include <iostream>
#include <map>
#include <vector>

#include "cli/command.h"

namespace ctl::cli {
namespace {

// Columns padded to their widest cell, two spaces apart, indented by two.
std::string columns(const std::vector<std::vector<std::string>>& rows) {
  std::vector<size_t> width;
  for (const auto& r : rows)
    for (size_t i = 0; i < r.size(); ++i) {
      if (width.size() <= i) width.push_back(0);
      width[i] = std::max(width[i], r[i].size());
    }
  std::string out;
  for (const auto& r : rows) {
    std::string line = " ";
    for (size_t i = 0; i < r.size(); ++i)
      line += i + 1 < r.size() ? fmt::format(" {:<{}} ", r[i], width[i]) : " " + r[i];
    while (!line.empty() && line.back() == ' ') line.pop_back();
    out += line + "\n";
  }
  return out;
}

std::string trimmed(double v) {
  std::string s = fmt::format("{:.3f}", v);
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  return s;
}

std::string info(const table::Table& t) {
  std::string out = fmt::format("Set: {}  Scene: {}{}\n", t.set, t.sceneNumber,
                                t.title.empty() ? "" : fmt::format(" \"{}\"", t.title));
  out += fmt::format("Frames: {}..{} ({} frames at {} fps)\n", t.firstFrame, t.lastFrame,
                     t.lastFrame - t.firstFrame + 1, trimmed(t.fps));
  // §4.5: the field ratio is height to width; the height follows from the width.
  out += fmt::format("Field: {}:{}  Width: {}  Height: {}\n", t.fieldH, t.fieldW, t.width,
                     t.width * t.fieldH / t.fieldW);

  // Each object's frames, all and visible, in one pass over the rows (by frame): linear
  // in rows and objects, so a table of a million objects is summarised in one read.
  struct Span {
    int first = 0, last = 0, count = 0;
    void add(int frame) {
      if (!count) first = frame;
      last = frame;
      ++count;
    }
  };
  std::vector<Span> all(t.objects.size() + 1), visible(t.objects.size() + 1);
  for (const auto& r : t.rows) {
    if (r.object < 1 || r.object > int(t.objects.size())) continue;
    all[size_t(r.object)].add(r.frame);
    if (r.visible) visible[size_t(r.object)].add(r.frame);
  }
  auto span = [&](int code, bool visibleOnly) {
    return code >= 1 && code <= int(t.objects.size()) ? (visibleOnly ? visible : all)[size_t(code)]
                                                      : Span{};
  };
  std::map<std::string, std::string> liveRanges;  // camera → its shots' frames
  for (const auto& s : t.shots) {
    std::string& out = liveRanges[s.camera];
    out += (out.empty() ? "" : ", ") + fmt::format("{}..{}", s.first, s.last);
  }
  auto live = [&](const std::string& camera) {
    auto it = liveRanges.find(camera);
    return it == liveRanges.end() ? std::string("-") : it->second;
  };

  std::vector<std::vector<std::string>> cams = {
      {"Code", "Name", "Start frame", "End frame", "Live"}};
  std::vector<std::vector<std::string>> cast = {
      {"Code", "Name", "Model", "Cue", "Cut", "Frame duration"}};
  std::vector<std::vector<std::string>> lights = {{"Code", "Name"}};
  for (const auto& o : t.objects) {
    std::string code = std::to_string(o.code);
    switch (o.kind) {
      case table::ObjectKind::Camera: {
        Span s = span(o.code, false);
        cams.push_back(
            {code, o.name, std::to_string(s.first), std::to_string(s.last), live(o.name)});
        break;
      }
      case table::ObjectKind::Cast: {
        Span s = span(o.code, true);  // cued at its first visible frame, cut after its last
        if (s.count)
          cast.push_back({code, o.name, o.model, std::to_string(s.first), std::to_string(s.last),
                          std::to_string(s.count)});
        else
          cast.push_back({code, o.name, o.model, "-", "-", "0"});
        break;
      }
      case table::ObjectKind::Light:
        lights.push_back({code, o.name});
        break;
    }
  }
  auto section = [&](const char* title, const std::vector<std::vector<std::string>>& rows) {
    out += fmt::format("{}:\n", title);
    out += rows.size() > 1 ? columns(rows) : "  none\n";
  };
  section("Cameras", cams);
  section("Cast", cast);
  section("Lights", lights);
  std::vector<std::vector<std::string>> shots = {{"Camera", "Frames", "Duration"}};
  for (const auto& s : t.shots)
    shots.push_back(
        {s.camera, fmt::format("{}..{}", s.first, s.last), std::to_string(s.last - s.first + 1)});
  section("Shots", shots);
  return out;
}

}  // namespace

Command addInfoCommand(CLI::App& app, Common& common) {
  auto* sub = app.add_subcommand(
      "info", "Summarise an animation: set, frames, cameras, cast, lights, shots");
  auto file = std::make_shared<std::string>();
  sub->add_option("FILE", *file, "The script or table")->required();
  sub->footer("Examples:\n  ctl info examples/procession.ctl\n  ctl info out/procession.table");
  addCommonFlags(sub, common);
  return {sub, [file, &common] {
            int status = kOk;
            auto t = loadTable(*file, common, status);
            if (!t) return status;
            std::cout << info(*t);
            return int(kOk);
          }};
}

}  // namespace ctl::cli
