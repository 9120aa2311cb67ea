#include "compiler/plan/catalogue_entries.h"

#include <algorithm>
#include <set>

#include "compiler/plan/scene_export.h"

namespace ctl {
using namespace decl;
namespace {

bool before(const SourceRange& a, const SourceRange& b) {
  return a.line != b.line ? a.line < b.line : a.col < b.col;
}

// A one-frame table of `objects` (their models through exportModels), each placed by
// one row at frame 1 with its initial values; a cast member wears `pose`.
table::Table entryTable(const Program& program, const std::vector<const Object*>& objects,
                        const std::string& pose) {
  table::Table t;
  t.title = "catalogue";
  t.set = program.scene.set.empty() ? "-" : program.scene.set;
  t.firstFrame = t.lastFrame = 1;
  for (size_t i = 0; i < objects.size(); ++i) {
    const Object& o = *objects[i];
    table::ObjectInfo info;
    info.code = int(i) + 1;
    info.kind = o.kind;  // a cast member or a light
    info.name = o.name;
    info.model = o.kind == ObjectKind::Cast ? o.model : "-";
    t.objects.push_back(info);
    table::Row row;
    row.frame = 1;
    row.object = info.code;
    if (o.kind == ObjectKind::Light) {
      // A light stands where it is declared; a cast member at the origin, unturned, so
      // that the front elevation looks at its front (+z, heading 0).
      row.position = o.position;
      row.heading = o.heading;
      row.tilt = o.tilt;
      row.intensity = o.intensity;
    } else {
      row.pose = pose;
    }
    t.rows.push_back(row);
  }
  t.models = exportModels(program, objects);
  return t;
}

}  // namespace

std::vector<CatalogueEntry> catalogueEntries(const Program& program, const SourceFile* file,
                                             const CatalogueOptions& options) {
  std::vector<CatalogueEntry> out;
  // exportModels reads the scene's set: one copy, its set changed per entry.
  Program p = program;

  std::vector<const SetDef*> sets;
  for (const auto& [name, s] : program.sets)
    if (s.range.file == file) sets.push_back(&s);
  std::sort(sets.begin(), sets.end(),
            [](const SetDef* a, const SetDef* b) { return before(a->range, b->range); });
  for (const SetDef* s : sets) {
    p.scene.set = s->name;
    std::vector<const Object*> lights;
    for (const auto& l : s->lights) lights.push_back(&l);
    out.push_back({CatalogueEntry::Kind::set, s->name, entryTable(p, lights, "-")});
  }

  // Cast members and lone models, in the order they are written.
  p.scene.set.clear();
  struct Cast {
    SourceRange at;
    Object object;  // a cast member, or one made up to wear a lone model
    std::vector<std::string> poses;
  };
  std::vector<Cast> cast;
  std::set<std::string> worn;  // models some set places or some cast member of the file wears
  for (const auto& [name, s] : program.sets)
    for (const auto& placed : s.models) worn.insert(placed.model);
  for (const auto& o : program.objects) {
    if (o.kind != ObjectKind::Cast || o.range.file != file) continue;
    Cast c{o.range, o, {o.model}};
    worn.insert(o.model);
    for (const auto& [cycle, poses] : o.cycles)
      for (const auto& pose : poses) {
        worn.insert(pose);
        if (std::find(c.poses.begin(), c.poses.end(), pose) == c.poses.end())
          c.poses.push_back(pose);
      }
    cast.push_back(std::move(c));
  }
  for (const auto& [name, m] : program.models) {
    if (m.range.file != file || worn.count(name)) continue;
    Object o;
    o.kind = ObjectKind::Cast;
    o.name = name;
    o.model = name;
    cast.push_back({m.range, std::move(o), {name}});
  }
  std::stable_sort(cast.begin(), cast.end(),
                   [](const Cast& a, const Cast& b) { return before(a.at, b.at); });
  for (const Cast& c : cast) {
    const size_t poses = options.allPoses ? c.poses.size() : 1;
    for (size_t i = 0; i < poses; ++i) {
      std::string label = i == 0 ? c.object.name : c.object.name + ": " + c.poses[i];
      out.push_back(
          {CatalogueEntry::Kind::cast, std::move(label), entryTable(p, {&c.object}, c.poses[i])});
    }
  }
  return out;
}

}  // namespace ctl
