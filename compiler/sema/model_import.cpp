#include "compiler/sema/model_import.h"

#include <fmt/format.h>

#include <algorithm>

namespace ctl {
using namespace decl;
namespace {

std::string rgb(const Rgb& c) {
  return fmt::format("({}, {}, {})", c[0], c[1], c[2]);
}

// The first field in which two materials of one name differ, as "its color is
// (1, 0, 0) here and (0.8, 0, 0) there"; empty when they are the same.
std::string difference(const Material& here, const Material& there) {
  auto says = [](const char* field, const std::string& a, const std::string& b) {
    return fmt::format("its {} is {} here and {} there", field, a, b);
  };
  if (here.colour != there.colour) return says("color", rgb(here.colour), rgb(there.colour));
  const std::pair<const char*, double Material::*> fields[] = {
      {"surface", &Material::surface},      {"reflection", &Material::reflection},
      {"mirror", &Material::mirror},        {"translucency", &Material::translucency},
      {"atten_rate", &Material::attenRate}, {"refraction", &Material::refraction}};
  for (const auto& [name, field] : fields)
    if (here.*field != there.*field)
      return says(name, fmt::format("{}", here.*field), fmt::format("{}", there.*field));
  if (here.texture != there.texture)
    return says("texture", here.texture.empty() ? "none" : "\"" + here.texture + "\"",
                there.texture.empty() ? "none" : "\"" + there.texture + "\"");
  return "";
}

void importMaterial(const Material& m, const SourceRange& at, FormContext& ctx) {
  auto [it, fresh] = ctx.names.emplace(m.name, Declaration{"material", m.range, true});
  if (fresh) {
    ctx.program.materials[m.name] = m;
    return;
  }
  auto old = ctx.program.materials.find(m.name);
  if (it->second.kind == "material" && old != ctx.program.materials.end()) {
    std::string diff = difference(m, old->second);
    if (diff.empty()) return;  // the same material, named again
    ctx.diags.error(m.range,
                    fmt::format("material '{}' is already defined, differently: {}", m.name, diff),
                    DiagCode::DuplicateName);
  } else {
    ctx.diags.error(m.range,
                    fmt::format("'{}' is already defined (as a {})", m.name, it->second.kind),
                    DiagCode::DuplicateName);
  }
  ctx.diags.note(it->second.range, "first defined here");
  ctx.diags.note(at, "the model file is read here");
}

}  // namespace

void importModel(Model& model, ModelFileUse& use, const SourceRange& at, FormContext& ctx) {
  model.sourceFile = use.path;
  for (const auto& m : use.contents.materials) importMaterial(m, at, ctx);
  model.primitives = use.contents.model.primitives;
  model.parts = use.contents.model.parts;  // the shapes are shared, never changed
  if (use.readOk && model.parts.empty())
    ctx.diags.error(
        at,
        fmt::format(
            "'{}' displays nothing: model '{}' needs a 'DISPLAY …' with its 'MADE_OF …' in it",
            use.named, model.name),
        DiagCode::EmptyModel);
}

void importLights(SetDef& set, ModelFileUse& use, const SourceRange& at, bool ownBackground,
                  bool ownFog, FormContext& ctx) {
  use.lightsTaken = true;
  const ModelFile& f = use.contents;
  if (use.readOk && f.lights.empty())
    ctx.diags.error(
        at,
        fmt::format("'{}' has no lights: a light starts with 'LT_TYPE 1' (point) or 'LT_TYPE 0' "
                    "(infinite)",
                    use.named),
        DiagCode::MissingValue);
  for (const auto& l : f.lights) {
    auto same = std::find_if(set.lights.begin(), set.lights.end(),
                             [&](const Object& o) { return o.name == l.name; });
    if (same != set.lights.end()) {
      ctx.diags.error(
          same->range,
          fmt::format("set '{}' takes a light '{}' from '{}': give this one another name", set.name,
                      l.name, use.named),
          DiagCode::DuplicateName);
      ctx.diags.note(l.range, "the file's light");
      continue;
    }
    set.lights.push_back(l);
  }
  if (f.background && !ownBackground) set.background = *f.background;
  if (f.fog && !ownFog) set.fog = *f.fog;
}

bool meetsImportedMaterial(const Material& m, FormContext& ctx) {
  auto it = ctx.names.find(m.name);
  if (it == ctx.names.end() || !it->second.fromModelFile) return false;
  auto old = ctx.program.materials.find(m.name);
  if (old == ctx.program.materials.end()) return false;
  std::string diff = difference(m, old->second);
  if (diff.empty()) return true;
  ctx.diags.error(m.range,
                  fmt::format("material '{}' is already defined by a model file, differently: {}",
                              m.name, diff),
                  DiagCode::DuplicateName);
  ctx.diags.note(it->second.range, "first defined here");
  return true;
}

void warnUnused(const ModelFileUse& use, Diagnostics& diags) {
  const ModelFile& f = use.contents;
  bool lighting = f.hasLighting() && !use.lightsTaken;
  if (!lighting && !f.hasCamera()) return;
  std::string lights = fmt::format("a set takes them with 'lights from \"{}\"'", use.named);
  if (lighting && f.hasCamera()) {
    const SourceRange& first = f.lightingAt.line < f.cameraAt.line ? f.lightingAt : f.cameraAt;
    diags.warning(
        first,
        fmt::format(
            "the lighting model and the camera of this file are not used: define lights and "
            "cameras in the script ({})",
            lights),
        DiagCode::UnusedModelFilePart);
  } else if (lighting) {
    diags.warning(
        f.lightingAt,
        fmt::format("the lighting model of this file is not used: define lights in the script ({})",
                    lights),
        DiagCode::UnusedModelFilePart);
  } else {
    diags.warning(
        f.cameraAt,
        "the camera of this file (XMAX … SCR_ROT) is not used: define cameras in the script",
        DiagCode::UnusedModelFilePart);
  }
  diags.note(use.firstNamed, "the file is read here");
}

}  // namespace ctl
