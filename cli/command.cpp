#include "cli/command.h"

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>

#include "base/atomic_write.h"
#include "base/file_read.h"
#include "compiler/plan/plan.h"
#include "runtime/image/image_io.h"

namespace ctl::cli {

void addCommonFlags(CLI::App* sub, Common& common) {
  sub->add_flag("--Werror,-W", common.werror, "Treat warnings as errors");
  sub->add_option("--diagnostics-format", common.diagFormat, "Diagnostics as text or json")
      ->check(CLI::IsMember({"text", "json"}));
  sub->add_option("--max-errors", common.maxErrors, "Stop printing errors after this many");
  sub->add_option("-I,--include", common.includes, "Also look for imports in this folder");
}

DiagnosticOptions diagOptions(const Common& c) {
  DiagnosticOptions o;
  o.warningsAsErrors = c.werror;
  o.json = c.diagFormat == "json";
  o.maxErrors = c.maxErrors;
  return o;
}

bool readInput(const std::string& path, std::string& out) {
  std::string error;
  std::optional<std::string> text = base::readFile(path, error);
  if (!text) {
    std::cerr << "ctl: error: " << error << "\n";
    return false;
  }
  out = std::move(*text);
  return true;
}

int usage(const std::string& message) {
  std::cerr << "ctl: error: " << message << "\n";
  return kUsage;
}

void makeParentFolder(const std::string& path) {
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  std::error_code ec;
  if (!dir.empty()) std::filesystem::create_directories(dir, ec);
}

int writeOutputImage(const std::string& path, const runtime::Image& image) {
  makeParentFolder(path);
  if (auto r = runtime::writeImage(path, image); !r) {
    std::cerr << "ctl: error: " << r.error << "\n";
    return kWriteError;
  }
  return kOk;
}

int writeOutput(const std::string& path, const std::string& text) {
  if (path == "-") {
    // Flushed and checked: `ctl compile x > /dev/full` fails instead of exiting 0.
    errno = 0;
    std::cout << text << std::flush;
    if (!std::cout) {
      std::cerr << fmt::format("ctl: error: cannot write the standard output: {}\n",
                               errno ? std::strerror(errno) : "write failed");
      return kWriteError;
    }
    return kOk;
  }
  makeParentFolder(path);
  if (base::WriteResult r = base::writeFileAtomic(path, text); !r) {
    std::cerr << "ctl: error: " << r.error << "\n";
    return kWriteError;
  }
  return kOk;
}

std::optional<table::Table> loadTable(const std::string& file, const Common& c, int& status,
                                      Provenance* provenance, SourceSet* keep) {
  std::string text;
  if (!readInput(file, text)) {
    status = kReadError;
    return {};
  }
  if (text.rfind("ctl-table ", 0) == 0) {
    table::ReadError err;
    auto t = table::read(text, err);
    if (!t) {
      std::cerr << fmt::format("{}:{}: error: {}\n", file, err.line, err.message);
      status = kScriptError;
    }
    return t;
  }
  Diagnostics diags(diagOptions(c));
  SourceSet local;
  SourceSet& sources = keep ? *keep : local;
  auto program = checkText(file, std::move(text), sources, diags, {c.includes});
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
