// What every `ctl` subcommand shares: exit codes, the common diagnostic flags,
// file I/O. Each command lives in its own cli/<name>_command.cpp and registers
// itself with main through one add…Command function.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "compiler/plan/provenance.h"
#include "compiler/sema/check.h"
#include "compiler/syntax/diagnostics.h"
#include "runtime/image/image.h"
#include "table/table.h"

namespace ctl::cli {

// Documented in the README.
enum Exit { kOk = 0, kScriptError = 1, kUsage = 2, kReadError = 3, kWriteError = 4 };

struct Common {
  std::string command;  // the subcommand being run, for its messages ("ctl render: error: …")
  bool werror = false;
  bool quiet = false;          // errors only: no warnings, no progress, no summary
  bool verbose = false;        // also what each step read and wrote, and how long it took
  std::string color = "auto";  // diagnostics: auto (a terminal without NO_COLOR), always, never
  std::string diagFormat = "text";
  size_t maxErrors = 20;
  std::vector<std::string> includes;
};

// A registered subcommand: its CLI11 app and what to run when it was chosen.
struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;
};

// --Werror, --diagnostics-format, --max-errors, -I, and the verbosity flags: for commands
// that read scripts.
void addCommonFlags(CLI::App* sub, Common& common);
// --quiet, --verbose, --color: for every command.
void addVerbosityFlags(CLI::App* sub, Common& common);
DiagnosticOptions diagOptions(const Common& c);

// A command's input: FILE (base/file_read: a regular file only), or standard input for "-".
// On failure prints
// "ctl COMMAND: error: cannot read 'FILE': REASON" and returns kReadError; else kOk.
int readInput(const Common& c, const std::string& path, std::string& out);
// --frames: a frame list (table/frame_list.h: 1-90, 1..90, 1-90x2, lists with commas), in
// ascending order; kOk, or the usage error printed.
int framesOption(const Common& c, const std::string& spec, std::vector<int>& frames);
// Whether ascending `frames` are every frame from the first to the last.
bool contiguous(const std::vector<int>& frames);
// "ctl COMMAND: SEVERITY: " on stderr, for the message that follows.
std::ostream& report(const Common& c, const char* severity);
// The name diagnostics give an input: "<stdin>" for "-".
std::string inputName(const std::string& path);
// "ctl COMMAND: error: MESSAGE" and a pointer to --help on stderr; returns kUsage, for a
// command's bad arguments.
int usage(const Common& c, const std::string& message);
// A command's output file, its folder made, written by base/atomic_write (never a
// half-written file; devices, FIFOs and symlinks written through), or standard output for
// "-": kOk, or kWriteError after "ctl COMMAND: error: cannot write 'PATH': REASON" (report()).
int writeOutput(const Common& c, const std::string& path, const std::string& text);
// Every command makes the folders its output needs ("-o out/plan.png" into a fresh
// checkout); a folder that cannot be made shows as the write's own error.
void makeParentFolder(const std::string& path);
// A command's picture: its folder made, written atomically (runtime/image_io); kOk, or
// "cannot write" through report() and kWriteError.
int writeOutputImage(const Common& c, const std::string& path, const runtime::Image& image);

// Loads FILE as a script (checked and planned) or, when it starts with the
// table header, as an animation table. Prints diagnostics; returns the exit
// code through `status` on failure. With `provenance` and `sources` (which must outlive
// it: the provenance points into the script's files), a script's plan also records where
// each value came from; a table records nothing.
std::optional<table::Table> loadTable(const std::string& file, const Common& c, int& status,
                                      Provenance* provenance = nullptr,
                                      SourceSet* sources = nullptr);

// The plan view of a planned script as `ctl plan` draws it by default (fitted, the set's
// wire frame under the tracks), written atomically to `path`: "" or the error. For
// `ctl watch --plan` and `ctl preview` (live/live_build.h).
std::string writePlanView(const Program& program, const table::Table& table,
                          const Provenance& provenance, const std::string& path, int width = 768);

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
Command addExportCommand(CLI::App& app, Common& common);
Command addFarmCommand(CLI::App& app, Common& common);
Command addWatchCommand(CLI::App& app, Common& common);
Command addPreviewCommand(CLI::App& app, Common& common);
Command addLspCommand(CLI::App& app, Common& common);

}  // namespace ctl::cli
