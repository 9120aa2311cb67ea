#include "compiler/sema/check.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <set>

#include "base/file_read.h"
#include "compiler/sema/appendix_a.h"
#include "compiler/sema/forms.h"
#include "compiler/sema/model_import.h"
#include "compiler/sema/resolve.h"
#include "compiler/syntax/parse.h"

namespace fs = std::filesystem;

namespace ctl {
using namespace decl;

std::string stdlibRoot() {
  if (const char* env = std::getenv("CTL_STDLIB"); env && *env) return env;
  // An installed ctl (`cmake --install`): PREFIX/bin/ctl finds PREFIX/share/ctl/stdlib.
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = exe.parent_path().parent_path() / "share" / "ctl" / "stdlib";
    if (fs::is_directory(installed, ec)) return installed.string();
  }
  return CTL_SOURCE_STDLIB;  // a ctl run from its build folder: the source tree's
}

namespace {

struct Loader {
  SourceSet& sources;
  Diagnostics& diags;
  const CheckOptions& options;
  std::set<std::string> done;                                   // canonical paths already loaded
  std::vector<std::string> stack;                               // import chain, for cycles
  std::vector<std::pair<const ast::File*, std::string>> order;  // files, imports first
  std::map<std::string, ModelFileUse> modelFiles;  // Appendix A files, by canonical path

  // Where `import "name"` looks, in order: the importing file's folder, each -I
  // folder, and the stdlib's parent (for `import "stdlib/…"`).
  std::vector<fs::path> searched(const std::string& fromDir) const {
    std::vector<fs::path> dirs = {fromDir};
    for (const auto& d : options.searchPath) dirs.push_back(d);
    dirs.push_back(fs::path(stdlibRoot()).parent_path());
    return dirs;
  }

  std::optional<std::string> find(const std::string& name, const std::string& fromDir) {
    for (const auto& d : searched(fromDir)) {
      fs::path p = fs::path(name).is_absolute() ? fs::path(name) : d / name;
      std::error_code ec;
      // Anything that exists is found, so that reading it says what it is (a directory,
      // a device, a FIFO) instead of "cannot find".
      if (fs::exists(p, ec)) return p.lexically_normal().string();
    }
    return {};
  }

  void loadText(const std::string& path, std::string text) {
    std::error_code ec;
    std::string canon = fs::weakly_canonical(path, ec).string();
    if (ec) canon = path;
    done.insert(canon);
    stack.push_back(canon);
    sources.files.push_back(std::make_unique<SourceFile>(path, std::move(text)));
    const SourceFile& file = *sources.files.back();
    sources.trees.push_back(std::make_unique<ast::File>(parse(file, diags)));
    const ast::File& tree = *sources.trees.back();
    std::string dir = fs::path(path).parent_path().string();
    if (dir.empty()) dir = ".";
    for (const auto& s : tree.stmts) {
      if (s.head != "import") continue;
      if (s.values.size() != 1 || s.values[0].kind != ast::Value::Kind::String || s.block ||
          !s.binding.empty()) {
        diags.error(s.range,
                    "'import' expects one file name in quotes: import \"stdlib/materials.ctl\"",
                    DiagCode::BadImport);
        continue;
      }
      const std::string& name = s.values[0].text;
      // Only scripts are imported: any other file's lines would be echoed in the parse
      // errors (an `import "/etc/passwd"` printed the password file).
      if (fs::path(name).extension() != ".ctl") {
        diags.error(s.values[0].range,
                    fmt::format("'{}' is not a script: an import names a .ctl file", name),
                    DiagCode::BadImport);
        continue;
      }
      auto found = find(name, dir);
      if (!found) {
        diags.error(s.values[0].range, fmt::format("cannot find '{}' to import", name),
                    DiagCode::ImportNotFound);
        if (!fs::path(name).is_absolute()) {
          std::string list;
          for (const auto& d : searched(dir))
            list += fmt::format("{}'{}'", list.empty() ? "" : ", ", d.string());
          diags.note({}, fmt::format("looked in {} (the importing file's folder, each -I folder, "
                                     "then the stdlib's parent)",
                                     list));
        }
        continue;
      }
      std::string c = fs::weakly_canonical(*found, ec).string();
      if (std::find(stack.begin(), stack.end(), c) != stack.end()) {
        diags.error(s.values[0].range,
                    fmt::format("import cycle: '{}' imports itself through '{}'", path, name),
                    DiagCode::ImportCycle);
        continue;
      }
      if (done.count(c)) continue;
      std::string error;
      std::optional<std::string> body = base::readFile(*found, error);
      if (!body) {
        diags.error(s.values[0].range, error, DiagCode::ImportUnreadable);
        continue;
      }
      loadText(*found, std::move(*body));
    }
    order.push_back({&tree, dir});
    stack.pop_back();
  }

  // `model NAME from "file"`, `lights from "file"`: found as an import is, read and
  // registered as a source (its diagnostics show its lines) once.
  ModelFileUse* openModelFile(const std::string& name, const std::string& fromDir,
                              const SourceRange& at) {
    auto found = find(name, fromDir);
    if (!found) {
      diags.error(at, fmt::format("cannot find the model file '{}'", name),
                  DiagCode::ModelFileNotFound);
      return nullptr;
    }
    std::error_code ec;
    std::string canon = fs::weakly_canonical(*found, ec).string();
    if (ec) canon = *found;
    if (auto it = modelFiles.find(canon); it != modelFiles.end()) return &it->second;
    std::string error;
    std::optional<std::string> body = base::readFile(*found, error);
    if (!body) {
      diags.error(at, fmt::format("the model file: {}", error), DiagCode::ModelFileUnreadable);
      return nullptr;
    }
    auto file = std::make_unique<SourceFile>(*found, std::move(*body));
    if (!looksLikeModelFile(*file)) {
      diags.error(at,
                  fmt::format("'{}' is not a model file: its first word is no Appendix A keyword "
                              "(docs/model-files.md), so its lines are not shown",
                              name),
                  DiagCode::ModelFileUnreadable);
      return nullptr;
    }
    sources.files.push_back(std::move(file));
    size_t errorsBefore = diags.errorCount();
    ModelFileUse use;
    use.named = name;
    use.path = *found;
    use.contents = readModelFile(*sources.files.back(), diags);
    use.readOk = diags.errorCount() == errorsBefore;
    use.firstNamed = at;
    return &modelFiles.emplace(canon, std::move(use)).first->second;
  }
};

// The first scene statement, in the order the files are read.
const ast::Stmt* firstScene(const Loader& loader) {
  for (const auto& [tree, dir] : loader.order)
    for (const auto& s : tree->stmts)
      if (s.head == "scene") return &s;
  return nullptr;
}

std::optional<Program> finish(Loader& loader, Diagnostics& diags, size_t errorsBefore) {
  if (diags.errorCount() > errorsBefore) return {};
  Program program;
  // The first scene's frame rate, before any statement: times in seconds anywhere use it.
  if (const ast::Stmt* scene = firstScene(loader))
    if (auto fps = sceneFps(*scene)) program.scene.fps = *fps;
  std::map<std::string, Declaration> names;
  for (const auto& [tree, dir] : loader.order) {
    program.files.push_back(tree->source);
    FormContext ctx{program, diags, names, dir, program.scene.range.valid(), {}, nullptr, {}};
    // A copy, not the structured binding: clang 14 (the fuzz build) cannot capture one.
    ctx.openModelFile = [&loader, folder = dir](const std::string& name, const SourceRange& at) {
      return loader.openModelFile(name, folder, at);
    };
    for (const auto& s : tree->stmts)
      if (s.head != "import") declare(s, ctx);
  }
  for (const auto& [path, use] : loader.modelFiles) warnUnused(use, diags);
  // The script itself is read last, after its imports.
  if (!loader.order.empty()) {
    const ast::File& script = *loader.order.back().first;
    const SourceRange file{script.source, 0, 0, 0, 0};
    bool empty = std::all_of(script.stmts.begin(), script.stmts.end(),
                             [](const ast::Stmt& s) { return s.head == "import"; });
    const char* scene = "add 'scene \"title\" { start 1; end 100 }'";
    if (loader.options.requireScene && !program.scene.range.valid())
      diags.error(file,
                  empty ? fmt::format("the script is empty: {} and what it shows", scene)
                        : fmt::format("the script has no scene to plan: {} (a file without "
                                      "one can only be imported)",
                                      scene),
                  DiagCode::NoScene);
    else if (empty)
      diags.warning(file,
                    script.stmts.empty()
                        ? "the script is empty: it has no statements"
                        : "the script only imports: it has no statements of its own",
                    DiagCode::EmptyScript);
  }
  StdlibIndex stdlib(stdlibRoot());
  resolve(program, diags, &stdlib);
  if (diags.errorCount() > errorsBefore) return {};
  return program;
}

}  // namespace

std::optional<Program> check(const std::string& path, SourceSet& sources, Diagnostics& diags,
                             const CheckOptions& options) {
  Loader loader{sources, diags, options, {}, {}, {}, {}};
  size_t before = diags.errorCount();
  std::string error;
  std::optional<std::string> text = base::readFile(path, error);
  if (!text) {
    sources.files.push_back(std::make_unique<SourceFile>(path, ""));
    diags.error(SourceRange{sources.files.back().get(), 0, 0, 0, 0}, error, DiagCode::Unreadable);
    return {};
  }
  loader.loadText(path, std::move(*text));
  return finish(loader, diags, before);
}

std::optional<Program> checkText(const std::string& path, std::string text, SourceSet& sources,
                                 Diagnostics& diags, const CheckOptions& options) {
  Loader loader{sources, diags, options, {}, {}, {}, {}};
  size_t before = diags.errorCount();
  loader.loadText(path, std::move(text));
  return finish(loader, diags, before);
}

}  // namespace ctl
