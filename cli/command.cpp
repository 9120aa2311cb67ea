#include "cli/command.h"

#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>

#include "base/atomic_write.h"
#include "base/file_read.h"
#include "compiler/plan/plan.h"
#include "runtime/image/image_io.h"
#include "table/frame_list.h"

namespace ctl::cli {

void addCommonFlags(CLI::App* sub, Common& common) {
  sub->add_flag("--Werror,-W", common.werror, "Treat warnings as errors");
  sub->add_option("--diagnostics-format", common.diagFormat, "Diagnostics as text or json")
      ->check(CLI::IsMember({"text", "json"}));
  sub->add_option("--max-errors", common.maxErrors, "Stop printing errors after this many");
  sub->add_option("-I,--include", common.includes, "Also look for imports in this folder");
  addVerbosityFlags(sub, common);
}

void addVerbosityFlags(CLI::App* sub, Common& common) {
  sub->add_flag("-q,--quiet", common.quiet, "Errors only: no warnings, progress or summary");
  sub->add_flag("-v,--verbose", common.verbose, "Also say what was read and written, and timings");
  sub->add_option("--color", common.color,
                  "Colour diagnostics: auto (on a terminal, unless NO_COLOR is set), always, never")
      ->check(CLI::IsMember({"auto", "always", "never"}));
}

DiagnosticOptions diagOptions(const Common& c) {
  DiagnosticOptions o;
  o.warningsAsErrors = c.werror;
  o.json = c.diagFormat == "json";
  o.maxErrors = c.maxErrors;
  o.warnings = !c.quiet;
  // https://no-color.org: NO_COLOR set (to anything) turns colour off, unless asked for.
  const bool terminal = ::isatty(STDERR_FILENO) != 0 && std::getenv("NO_COLOR") == nullptr;
  o.color = c.color == "always" || (c.color == "auto" && terminal);
  return o;
}

int readInput(const Common& c, const std::string& path, std::string& out) {
  if (path == "-") {
    std::ostringstream ss;
    ss << std::cin.rdbuf();
    out = ss.str();
    if (!std::cin.bad()) return kOk;
    report(c, "error") << "cannot read the standard input\n";
    return kReadError;
  }
  std::string error;  // "cannot read 'PATH': REASON" (base/file_read: regular files only)
  std::optional<std::string> text = base::readFile(path, error);
  if (!text) {
    report(c, "error") << error << "\n";
    return kReadError;
  }
  out = std::move(*text);
  return kOk;
}

int framesOption(const Common& c, const std::string& spec, std::vector<int>& frames) {
  std::string error;
  auto list = table::parseFrameList(spec, error);
  if (!list) return usage(c, "--frames: " + error);
  frames = std::move(*list);
  return kOk;
}

bool contiguous(const std::vector<int>& frames) {
  return frames.empty() || size_t(frames.back() - frames.front()) + 1 == frames.size();
}

std::ostream& report(const Common& c, const char* severity) {
  return std::cerr << (c.command.empty() ? "ctl" : "ctl " + c.command) << ": " << severity << ": ";
}

std::string inputName(const std::string& path) {
  return path == "-" ? "<stdin>" : path;
}

int usage(const Common& c, const std::string& message) {
  report(c, "error") << message << "\nRun '" << (c.command.empty() ? "ctl" : "ctl " + c.command)
                     << " --help' for usage.\n";
  return kUsage;
}

void makeParentFolder(const std::string& path) {
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  std::error_code ec;
  if (!dir.empty()) std::filesystem::create_directories(dir, ec);
}

int writeOutputImage(const Common& c, const std::string& path, const runtime::Image& image) {
  makeParentFolder(path);
  if (auto r = runtime::writeImage(path, image); !r) {
    report(c, "error") << r.error << "\n";
    return kWriteError;
  }
  return kOk;
}

int writeOutput(const Common& c, const std::string& path, const std::string& text) {
  if (path == "-") {
    // Flushed and checked: `ctl compile x > /dev/full` fails instead of exiting 0.
    errno = 0;
    std::cout << text << std::flush;
    if (!std::cout) {
      const int failure = errno;  // before report() writes to stderr
      report(c, "error") << "cannot write the standard output: "
                         << (failure ? std::strerror(failure) : "write failed") << "\n";
      return kWriteError;
    }
    return kOk;
  }
  makeParentFolder(path);
  if (base::WriteResult r = base::writeFileAtomic(path, text); !r) {
    report(c, "error") << r.error << "\n";
    return kWriteError;
  }
  return kOk;
}

std::optional<table::Table> loadTable(const std::string& file, const Common& c, int& status,
                                      Provenance* provenance, SourceSet* keep) {
  std::string text;
  if (int rc = readInput(c, file, text); rc != kOk) {
    status = rc;
    return {};
  }
  if (text.rfind("ctl-table ", 0) == 0) {
    table::ReadError err;
    auto t = table::read(text, err);
    if (!t) {
      std::cerr << fmt::format("{}:{}: error: {}\n", inputName(file), err.line, err.message);
      status = kScriptError;
    }
    return t;
  }
  Diagnostics diags(diagOptions(c));
  SourceSet local;
  SourceSet& sources = keep ? *keep : local;
  CheckOptions options{c.includes, /*requireScene=*/true};
  auto program = checkText(inputName(file), std::move(text), sources, diags, options);
  std::optional<table::Table> t;
  if (program) t = plan(*program, diags, provenance);
  diags.print(std::cerr);
  if (!t || diags.hasErrors()) {
    status = kScriptError;
    return {};
  }
  return t;
}

}  // namespace ctl::cli
