// ctl fmt [--check] FILE…: one canonical layout, comments kept (compiler/syntax/format.h).
#include <fmt/format.h>

#include <iostream>

#include "cli/command.h"
#include "compiler/syntax/format.h"
#include "compiler/syntax/parse.h"

namespace ctl::cli {

Command addFmtCommand(CLI::App& app, Common& common) {
  auto* sub =
      app.add_subcommand("fmt", "Rewrite scripts in the one canonical layout (comments kept)");
  auto files = std::make_shared<std::vector<std::string>>();
  auto checkOnly = std::make_shared<bool>(false);
  sub->add_option("FILE", *files,
                  "Scripts to format in place; - formats standard input to standard output")
      ->required();
  sub->add_flag("--check", *checkOnly,
                "Change nothing; list files that are not formatted, exit 1 if any");
  sub->footer(
      "Examples:\n  ctl fmt examples/procession.ctl\n  ctl fmt --check examples/*.ctl "
      "stdlib/*/*.ctl\n  ctl fmt - < messy.ctl > tidy.ctl");
  addCommonFlags(sub, common);
  return {sub, [files, checkOnly, &common] {
            Diagnostics diags(diagOptions(common));
            std::vector<std::unique_ptr<SourceFile>> sources;
            int status = kOk;
            for (const auto& f : *files) {
              std::string text;
              if (int rc = readInput(common, f, text); rc != kOk) {
                status = rc;
                continue;
              }
              sources.push_back(std::make_unique<SourceFile>(inputName(f), text));
              size_t before = diags.errorCount();
              ast::File tree = parse(*sources.back(), diags);
              if (diags.errorCount() > before)
                continue;  // never rewrite a file that does not parse
              std::string formatted = format(tree);
              if (f == "-" && !*checkOnly) {  // a filter: standard input to standard output
                std::cout << formatted;
                continue;
              }
              if (formatted == text) continue;
              if (*checkOnly) {
                std::cout << fmt::format("{}: not formatted (run 'ctl fmt {}')\n", inputName(f), f);
                if (status == kOk) status = kScriptError;
              } else if (writeOutput(common, f, formatted) != kOk) {
                status = kWriteError;
              }
            }
            diags.print(std::cerr);
            if (diags.hasErrors() && status == kOk) status = kScriptError;
            return status;
          }};
}

}  // namespace ctl::cli
