// ctl: the command-line entry point. Each subcommand is one phase's entry point;
// exit codes are documented in the README (0 ok, 1 script errors, 2 usage,
// 3 cannot read input, 4 cannot write output).
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <fstream>
#include <iostream>
#include <sstream>

#include "compiler/diagnostics.h"
#include "compiler/check.h"
#include "compiler/parse.h"

namespace {

enum Exit { kOk = 0, kScriptError = 1, kUsage = 2, kReadError = 3, kWriteError = 4 };

struct Common {
  bool werror = false;
  std::string diagFormat = "text";
  size_t maxErrors = 20;
  std::vector<std::string> includes;
};

ctl::DiagnosticOptions diagOptions(const Common& c) {
  ctl::DiagnosticOptions o;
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

int runCheck(const std::vector<std::string>& files, const Common& c) {
  ctl::Diagnostics diags(diagOptions(c));
  ctl::SourceSet sources;
  for (const auto& f : files) {
    std::string text;
    if (!readFile(f, text)) {
      std::cerr << fmt::format("ctl: error: cannot read '{}'\n", f);
      return kReadError;
    }
    ctl::checkText(f, std::move(text), sources, diags, {c.includes});
  }
  diags.print(std::cerr);
  return diags.hasErrors() ? kScriptError : kOk;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Controller: plan and render 3D animation from .ctl scene scripts"};
  app.set_version_flag("--version", std::string("ctl ") + CTL_VERSION);
  app.require_subcommand(1);
  Common common;
  auto addCommon = [&](CLI::App* sub) {
    sub->add_flag("--Werror,-W", common.werror, "Treat warnings as errors");
    sub->add_option("--diagnostics-format", common.diagFormat, "Diagnostics as text or json")
        ->check(CLI::IsMember({"text", "json"}));
    sub->add_option("--max-errors", common.maxErrors, "Stop printing errors after this many");
    sub->add_option("-I,--include", common.includes, "Also look for imports in this folder");
  };

  std::vector<std::string> checkFiles;
  auto* check = app.add_subcommand("check", "Parse and check scripts; report every problem");
  check->add_option("FILE", checkFiles, "Scripts to check")->required()->check(CLI::ExistingFile);
  addCommon(check);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int rc = app.exit(e);
    return rc == 0 ? kOk : kUsage;
  }
  if (check->parsed()) return runCheck(checkFiles, common);
  return kUsage;
}
