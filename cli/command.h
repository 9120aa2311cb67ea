// What every `ctl` subcommand shares: exit codes, the common diagnostic flags,
// file I/O. Each command lives in its own cli/<name>_command.cpp and registers
// itself with main through one add…Command function.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "compiler/sema/check.h"
#include "compiler/syntax/diagnostics.h"
#include "compiler/plan/provenance.h"
#include "runtime/image/image.h"
#include "table/table.h"

namespace ctl::cli {

// Documented in the README.
enum Exit { kOk = 0, kScriptError = 1, kUsage = 2, kReadError = 3, kWriteError = 4 };

struct Common {
  bool werror = false;
  std::string diagFormat = "text";
  size_t maxErrors = 20;
  std::vector<std::string> includes;
};

// A registered subcommand: its CLI11 app and what to run when it was chosen.
struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;
};

void addCommonFlags(CLI::App* sub, Common& common);
DiagnosticOptions diagOptions(const Common& c);

// A command's input file (base/file_read: a regular file only): false after
// "ctl: error: cannot read 'PATH': REASON" on stderr.
bool readInput(const std::string& path, std::string& out);
// "ctl: error: MESSAGE" on stderr; returns kUsage, for a command's bad arguments.
int usage(const std::string& message);
// A command's output file, its folder made, written by base/atomic_write (never a
// half-written file; devices, FIFOs and symlinks written through), or standard output for
// "-": kOk, or kWriteError after "ctl: error: cannot write 'PATH': REASON" on stderr.
int writeOutput(const std::string& path, const std::string& text);
// Every command makes the folders its output needs ("-o out/plan.png" into a fresh
// checkout); a folder that cannot be made shows as the write's own error.
void makeParentFolder(const std::string& path);
// A command's picture: its folder made, written atomically (runtime/image_io); kOk, or
// "cannot write" on stderr and kWriteError.
int writeOutputImage(const std::string& path, const runtime::Image& image);

// Loads FILE as a script (checked and planned) or, when it starts with the
// table header, as an animation table. Prints diagnostics; returns the exit
// code through `status` on failure. With `provenance` and `sources` (which must outlive
// it: the provenance points into the script's files), a script's plan also records where
// each value came from; a table records nothing.
std::optional<table::Table> loadTable(const std::string& file, const Common& c, int& status,
                                      Provenance* provenance = nullptr,
                                      SourceSet* sources = nullptr);

Command addCheckCommand(CLI::App& app, Common& common);
Command addFmtCommand(CLI::App& app, Common& common);
Command addCompileCommand(CLI::App& app, Common& common);
Command addPlotCommand(CLI::App& app, Common& common);
Command addStatusCommand(CLI::App& app, Common& common);
Command addInfoCommand(CLI::App& app, Common& common);
Command addRenderCommand(CLI::App& app, Common& common);
Command addPlanCommand(CLI::App& app, Common& common);
Command addStoryboardCommand(CLI::App& app, Common& common);
Command addVideoCommand(CLI::App& app, Common& common);
Command addPencilCommand(CLI::App& app, Common& common);
Command addCatalogueCommand(CLI::App& app, Common& common);
Command addFarmCommand(CLI::App& app, Common& common);

}  // namespace ctl::cli
