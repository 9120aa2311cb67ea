// ctl status FILE --object NAME --frame N [--format json]: the status read-out of
// §4.3.1 (Fig 4.8: Frame, Camera, Zoom, Tilt, Screen, Pos …) for any object — every
// parameter's value at the frame and where it came from: keyed there, interpolated by
// which key (and where its start value came from), held, declared, or the default.
#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/command.h"
#include "compiler/syntax/spelling.h"

namespace ctl::cli {
namespace {

std::string num(double v) {
  std::string s = fmt::format("{:.3f}", v);
  return s == "-0.000" ? "0.000" : s;
}

std::string vec(const table::Vec3& v) {
  return fmt::format("({}, {}, {})", num(v[0]), num(v[1]), num(v[2]));
}

// JSON numbers with the table's six decimals, so read-outs do not depend on the last bits.
double r6(double v) {
  double r = std::round(v * 1e6) / 1e6;
  return r == 0 ? 0.0 : r;
}
nlohmann::json r6(const table::Vec3& v) {
  return {r6(v[0]), r6(v[1]), r6(v[2])};
}

struct Line {
  std::string name;   // "Zoom"
  std::string param;  // the provenance key: "zoom"
  std::string text;   // the value as printed
  nlohmann::json value;
};

// "Camera", "Cast", "Light": the table's word, capitalised for the read-out.
std::string kindWord(table::ObjectKind k) {
  std::string w(table::kindName(k));
  w[0] = char(w[0] - 'a' + 'A');
  return w;
}

std::vector<Line> linesOf(const table::ObjectInfo& o, const table::Row& r) {
  std::vector<Line> out;
  auto add = [&](std::string name, std::string param, std::string text, nlohmann::json v) {
    out.push_back({std::move(name), std::move(param), std::move(text), std::move(v)});
  };
  if (o.kind == table::ObjectKind::Camera) {
    add("Zoom", "zoom", num(r.zoom), r6(r.zoom));
    add("Tilt", "tilt", num(r.tilt), r6(r.tilt));
    add("Screen", "screen", num(r.screen), r6(r.screen));
  }
  add("Pos", "position", vec(r.position), r6(r.position));
  add("Height", "height", num(r.position[1]), r6(r.position[1]));
  add("Heading", "heading", num(r.heading), r6(r.heading));
  if (o.kind != table::ObjectKind::Camera) add("Tilt", "tilt", num(r.tilt), r6(r.tilt));
  add("Rotation", "rotation", fmt::format("{} about {}", num(r.rotation), vec(r.rotationAxis)),
      {{"degrees", r6(r.rotation)}, {"axis", r6(r.rotationAxis)}});
  if (o.kind == table::ObjectKind::Light)
    add("Intensity", "intensity", num(r.intensity), r6(r.intensity));
  if (o.kind == table::ObjectKind::Cast) {
    add("Pose", "pose", r.pose, r.pose);
    add("Scale", "scale", num(r.scale), r6(r.scale));
    add("Squash", "squash", fmt::format("{} along {}", num(r.squash), vec(r.squashAxis)),
        {{"factor", r6(r.squash)}, {"axis", r6(r.squashAxis)}});
    add("Visible", "visible", r.visible ? "yes" : "no", r.visible);
    for (const auto& c : r.colours)
      add(fmt::format("Colour {}", c.material), "colour " + c.material, vec(c.rgb), r6(c.rgb));
  }
  return out;
}

nlohmann::json where(const SourceRange& r) {
  if (!r.valid()) return nullptr;
  return location(r);
}

nlohmann::json originJson(const Origin& o) {
  nlohmann::json j = {{"source", sourceName(o.source)}, {"statement", where(o.at)}};
  if (!o.detail.empty()) j["detail"] = o.detail;
  if (o.start != Start::None) {
    nlohmann::json s = {{"from", startName(o.start)}, {"statement", where(o.startAt)}};
    if (o.start == Start::Existing || o.start == Start::Preceding) s["frame"] = o.startFrame;
    j["start"] = s;
  }
  if (!o.effects.empty()) {
    j["effects"] = nlohmann::json::array();
    for (const auto& e : o.effects)
      j["effects"].push_back({{"what", e.what}, {"statement", where(e.at)}});
  }
  return j;
}

}  // namespace

Command addStatusCommand(CLI::App& app, Common& common) {
  auto* sub =
      app.add_subcommand("status", "An object's parameters at a frame, and where each came from");
  struct Opts {
    std::string file, object, format = "text";
    int frame = 0;
  };
  auto o = std::make_shared<Opts>();
  sub->add_option("FILE", o->file, "The script (or a table: values only)")->required();
  sub->add_option("--object", o->object, "The camera, cast member or light")->required();
  sub->add_option("--frame", o->frame, "The frame")->required();
  sub->add_option("--format", o->format, "text or json")->check(CLI::IsMember({"text", "json"}));
  sub->footer(
      "Examples:\n  ctl status examples/procession.ctl --object blue --frame 40\n  ctl status "
      "out/procession.table --object chief --frame 1 --format json");
  addCommonFlags(sub, common);
  return {sub, [o, &common] {
            int status = kOk;
            Provenance prov;
            SourceSet sources;
            auto t = loadTable(o->file, common, status, &prov, &sources);
            if (!t) return status;
            const table::ObjectInfo* info = nullptr;
            std::vector<std::string> names;
            for (const auto& obj : t->objects) {
              names.push_back(obj.name);
              if (obj.name == o->object) info = &obj;
            }
            if (!info) {
              std::string hint = closestMatch(o->object, names);
              report(common, "error")
                  << fmt::format("no object '{}' in '{}'{}\n", o->object, o->file,
                                 hint.empty() ? "" : fmt::format("; did you mean '{}'?", hint));
              return int(kUsage);
            }
            const table::Row* row = nullptr;
            for (const auto& r : t->rows)
              if (r.frame == o->frame && r.object == info->code) row = &r;
            if (!row) {
              report(common, "error")
                  << fmt::format("frame {} is outside the scene (frames {}..{})\n", o->frame,
                                 t->firstFrame, t->lastFrame);
              return int(kUsage);
            }
            bool fromTable = prov.objects.empty();
            auto originOf = [&](const Line& l) {
              if (fromTable) {
                Origin org;
                org.source = Source::Table;
                return org;
              }
              const Origin* org = prov.find(info->code, l.param, o->frame);
              return org ? *org : Origin{};
            };
            auto lines = linesOf(*info, *row);
            if (o->format == "json") {
              nlohmann::json j = {{"frame", o->frame},
                                  {"object",
                                   {{"name", info->name},
                                    {"kind", kindWord(info->kind)},
                                    {"code", info->code},
                                    {"model", info->model}}}};
              j["parameters"] = nlohmann::json::array();
              for (const auto& l : lines) {
                nlohmann::json p = {{"name", l.param}, {"value", l.value}};
                p.update(originJson(originOf(l)));
                j["parameters"].push_back(p);
              }
              std::cout << j.dump(2) << "\n";
              return int(kOk);
            }
            std::string out = fmt::format("Frame: {}\n{}: {} (code {}{})\n", o->frame,
                                          kindWord(info->kind), info->name, info->code,
                                          info->model != "-" ? ", model " + info->model : "");
            size_t width = 0, valueWidth = 0;
            for (const auto& l : lines) {
              width = std::max(width, l.name.size() + 1);
              valueWidth = std::max(valueWidth, l.text.size());
            }
            for (const auto& l : lines)  // Pos: the ground position's origin; Height has y's
              out += fmt::format("{:<{}} {:<{}}  {}{}\n", l.name + ":", width, l.text, valueWidth,
                                 l.param == "position" ? "x, z: " : "", describe(originOf(l)));
            std::cout << out;
            return int(kOk);
          }};
}

}  // namespace ctl::cli
