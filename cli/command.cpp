#include "cli/command.h"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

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

bool readFile(const std::string& path, std::string& out) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream ss;
  ss << in.rdbuf();
  out = ss.str();
  return !in.bad();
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
    std::cerr << fmt::format("ctl: error: cannot write '{}': {}\n", path, r.error);
    return kWriteError;
  }
  return kOk;
}

bool writeFileAtomic(const std::string& path, const std::string& text) {
  makeParentFolder(path);
  std::string tmp = path + ".ctl-tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) return false;
    out << text;
    out.close();
    if (!out) {
      std::filesystem::remove(tmp);
      return false;
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) std::filesystem::remove(tmp);
  return !ec;
}

std::optional<table::Table> loadTable(const std::string& file, const Common& c, int& status,
                                      Provenance* provenance, SourceSet* keep) {
  std::string text;
  if (!readFile(file, text)) {
    std::cerr << fmt::format("ctl: error: cannot read '{}'\n", file);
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
