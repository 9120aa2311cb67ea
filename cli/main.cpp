// ctl: the command-line entry point. Each subcommand is one phase's entry point;
// exit codes are documented in the README (0 ok, 1 script errors, 2 usage,
// 3 cannot read input, 4 cannot write output).
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "compiler/diagnostics.h"
#include "compiler/check.h"
#include "compiler/format.h"
#include "compiler/parse.h"
#include "compiler/plan.h"
#include "table/table.h"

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

// Writes atomically: a temp file beside the target, then rename.
bool writeFileAtomic(const std::string& path, const std::string& text) {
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

int runFmt(const std::vector<std::string>& files, bool checkOnly, const Common& c) {
  ctl::Diagnostics diags(diagOptions(c));
  std::vector<std::unique_ptr<ctl::SourceFile>> sources;
  int status = kOk;
  for (const auto& f : files) {
    std::string text;
    if (!readFile(f, text)) {
      std::cerr << fmt::format("ctl: error: cannot read '{}'\n", f);
      status = kReadError;
      continue;
    }
    sources.push_back(std::make_unique<ctl::SourceFile>(f, text));
    size_t before = diags.errorCount();
    ctl::ast::File tree = ctl::parse(*sources.back(), diags);
    if (diags.errorCount() > before) continue;  // never rewrite a file that does not parse
    std::string formatted = ctl::format(tree);
    if (formatted == text) continue;
    if (checkOnly) {
      std::cout << fmt::format("{}: not formatted (run 'ctl fmt {}')\n", f, f);
      if (status == kOk) status = kScriptError;
    } else if (!writeFileAtomic(f, formatted)) {
      std::cerr << fmt::format("ctl: error: cannot write '{}'\n", f);
      status = kWriteError;
    }
  }
  diags.print(std::cerr);
  if (diags.hasErrors() && status == kOk) status = kScriptError;
  return status;
}

int runCompile(const std::string& file, const std::string& output, const Common& c) {
  ctl::Diagnostics diags(diagOptions(c));
  ctl::SourceSet sources;
  std::string text;
  if (!readFile(file, text)) {
    std::cerr << fmt::format("ctl: error: cannot read '{}'\n", file);
    return kReadError;
  }
  auto program = ctl::checkText(file, std::move(text), sources, diags, {c.includes});
  std::optional<ctl::table::Table> table;
  if (program) table = ctl::plan(*program, diags);
  diags.print(std::cerr);
  if (!table || diags.hasErrors()) return kScriptError;
  std::string out = ctl::table::write(*table);
  if (output.empty() || output == "-") {
    std::cout << out;
    return kOk;
  }
  if (!writeFileAtomic(output, out)) {
    std::cerr << fmt::format("ctl: error: cannot write '{}'\n", output);
    return kWriteError;
  }
  return kOk;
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

  std::vector<std::string> fmtFiles;
  bool fmtCheck = false;
  auto* fmtCmd = app.add_subcommand("fmt", "Rewrite scripts in the one canonical layout (comments kept)");
  fmtCmd->add_option("FILE", fmtFiles, "Scripts to format in place")->required()->check(CLI::ExistingFile);
  fmtCmd->add_flag("--check", fmtCheck, "Change nothing; list files that are not formatted, exit 1 if any");
  addCommon(fmtCmd);

  std::string compileFile, compileOut;
  auto* compile = app.add_subcommand("compile", "Plan the motion and write the animation table");
  compile->add_option("FILE", compileFile, "The script")->required()->check(CLI::ExistingFile);
  compile->add_option("-o,--output", compileOut, "Table file to write (default: standard output)");
  addCommon(compile);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int rc = app.exit(e);
    return rc == 0 ? kOk : kUsage;
  }
  if (check->parsed()) return runCheck(checkFiles, common);
  if (compile->parsed()) return runCompile(compileFile, compileOut, common);
  if (fmtCmd->parsed()) return runFmt(fmtFiles, fmtCheck, common);
  return kUsage;
}
