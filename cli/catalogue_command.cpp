// ctl catalogue [FILES…] [--show all|sets|cast] [--poses] [--width W] [--samples N]
// [--columns N] [--title T] -o menu.png: the set and cast menus (thesis §2.4.1, §2.4.2,
// Figs 2.2, 2.6; docs/catalogue.md) — a front elevation of every set and cast member the
// files define, ray traced and labelled, on one sheet. Default: the whole stdlib.
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>

#include "cli/command.h"
#include "compiler/plan/catalogue_entries.h"
#include "runtime/image/image_io.h"
#include "runtime/output/catalogue.h"
#include "runtime/output/render_job.h"

namespace ctl::cli {
namespace {

namespace fs = std::filesystem;

struct CatalogueArgs {
  std::vector<std::string> files;
  std::string output, show = "all", title;
  bool poses = false;
  int width = 240, samples = 4, columns = 4;
};

// Every script under the stdlib folder, in path order.
std::vector<std::string> stdlibFiles() {
  std::vector<std::string> out;
  std::error_code ec;
  for (fs::recursive_directory_iterator it(stdlibRoot(), ec), end; !ec && it != end;
       it.increment(ec))
    if (it->is_regular_file() && it->path().extension() == ".ctl")
      out.push_back(it->path().string());
  std::sort(out.begin(), out.end());
  return out;
}

std::string count(size_t n, const char* one, const char* many) {
  return fmt::format("{} {}", n, n == 1 ? one : many);
}

int run(const CatalogueArgs& a, const Common& common) {
  if (!runtime::isImageFormat(a.output))
    return usage(
        common,
        fmt::format(
            "output '{}': the extension names the format: .png, .exr, .tif, .tiff, .jpg or .jpeg",
            a.output));
  const bool wholeStdlib = a.files.empty();
  const std::vector<std::string> files = wholeStdlib ? stdlibFiles() : a.files;
  if (files.empty()) {
    report(common, "error") << fmt::format("no scripts in the stdlib folder '{}'\n", stdlibRoot());
    return kReadError;
  }

  const auto start = std::chrono::steady_clock::now();
  std::vector<CatalogueEntry> entries;
  for (const std::string& file : files) {
    std::string text;
    if (int rc = readInput(common, file, text); rc != kOk) return rc;
    Diagnostics diags(diagOptions(common));
    SourceSet sources;
    auto program = checkText(file, std::move(text), sources, diags, {common.includes});
    diags.print(std::cerr);
    if (!program || diags.hasErrors()) return kScriptError;
    CatalogueOptions options;
    options.allPoses = a.poses;
    auto found = catalogueEntries(*program, sources.files.front().get(), options);
    if (found.empty()) {
      // The whole stdlib includes files of materials alone; a file named is meant to show.
      if (wholeStdlib) continue;
      report(common, "error") << fmt::format(
          "'{}' defines no sets or cast members, and no models to cast: nothing "
          "to show\n",
          file);
      return kScriptError;
    }
    for (auto& e : found) entries.push_back(std::move(e));
  }
  // The set menu first, then the cast menu (Figs 2.2, 2.6).
  std::stable_partition(entries.begin(), entries.end(), [](const CatalogueEntry& e) {
    return e.kind == CatalogueEntry::Kind::set;
  });
  const auto sets = size_t(std::count_if(entries.begin(), entries.end(), [](const auto& e) {
    return e.kind == CatalogueEntry::Kind::set;
  }));
  const size_t cast = entries.size() - sets;
  if (a.show == "sets")
    entries.resize(sets);
  else if (a.show == "cast")
    entries.erase(entries.begin(), entries.begin() + long(sets));
  if (entries.empty()) {
    report(common, "error") << fmt::format(
        "the files define no {}\n", a.show == "sets" ? "sets" : "cast members or models to cast");
    return kScriptError;
  }

  runtime::CatalogueSettings settings;
  settings.width = a.width;
  settings.samplesPerAxis = runtime::samplesPerAxis(a.samples);
  settings.columns = a.columns;
  // The menus shown: those asked for that have something in them.
  const bool showSets = a.show != "cast" && sets > 0, showCast = a.show != "sets" && cast > 0;
  const std::string what = showSets && showCast ? count(sets, "set", "sets") + ", " +
                                                      count(cast, "cast member", "cast members")
                           : showSets ? count(sets, "set", "sets")
                                      : count(cast, "cast member", "cast members");
  settings.title = !a.title.empty()       ? a.title
                   : showSets && showCast ? "Set and cast menu: " + what
                   : showSets             ? "Set menu: " + what
                                          : "Cast menu: " + what;
  std::vector<runtime::CatalogueCell> cells;
  for (const CatalogueEntry& e : entries) {
    const auto elevation =
        e.kind == CatalogueEntry::Kind::set ? runtime::Elevation::set : runtime::Elevation::cast;
    try {
      cells.push_back({e.label, runtime::renderElevation(e.table, elevation, settings)});
    } catch (const std::exception& ex) {
      report(common, "error") << fmt::format("'{}': {}\n", e.label, ex.what());
      return kScriptError;
    }
  }
  const runtime::Image sheet = runtime::catalogueSheet(cells, settings);
  if (int status = writeOutputImage(common, a.output, sheet); status != kOk) return status;
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << fmt::format("{}: {}, {} x {} each, {:.1f} s\n", a.output, what, a.width,
                           std::max(1, a.width * 3 / 4), seconds);
  return kOk;
}

}  // namespace

Command addCatalogueCommand(CLI::App& app, Common& common) {
  auto* sub = app.add_subcommand(
      "catalogue", "The set and cast menus: a labelled front elevation of each on one sheet");
  auto a = std::make_shared<CatalogueArgs>();
  sub->add_option("FILES", a->files, "Scripts whose sets and cast to show (default: the stdlib)");
  sub->add_option("--show", a->show, "Which menu: all, sets or cast")
      ->check(CLI::IsMember({"all", "sets", "cast"}))
      ->default_str("all");
  sub->add_flag("--poses", a->poses, "Every pose of each cast member's cycles, not only its first");
  sub->add_option("--width", a->width, "Width of each view in pixels; the height is 3/4 of it")
      ->check(CLI::Range(16, 4096))
      ->default_str("240");
  sub->add_option("--samples", a->samples, "Samples per pixel")
      ->check(CLI::Range(1, 1024))
      ->default_str("4");
  sub->add_option("--columns", a->columns, "Views per row")
      ->check(CLI::Range(1, 100))
      ->default_str("4");
  sub->add_option("--title", a->title, "A line above the views (default: the menu and a count)");
  sub->add_option("-o,--output", a->output, "Image to write (.png, .tif, .jpg, .exr)")->required();
  sub->footer(
      "Examples:\n  ctl catalogue --show sets -o out/set-menu.png\n  ctl catalogue "
      "stdlib/cast/robot.ctl --poses -o out/robot-poses.png");
  addCommonFlags(sub, common);
  return {sub, [a, &common] { return run(*a, common); }};
}

}  // namespace ctl::cli
