// ctl check FILE…: parse and check scripts; report every problem.
#include <fmt/format.h>

#include <iostream>

#include "cli/command.h"

namespace ctl::cli {

Command addCheckCommand(CLI::App& app, Common& common) {
  auto* sub = app.add_subcommand("check", "Parse and check scripts; report every problem");
  auto files = std::make_shared<std::vector<std::string>>();
  sub->add_option("FILE", *files, "Scripts to check")->required();
  sub->footer(
      "Examples:\n  ctl check examples/procession.ctl\n  ctl check --Werror examples/*.ctl\n  ctl "
      "check - < scene.ctl");
  addCommonFlags(sub, common);
  return {sub, [files, &common] {
            Diagnostics diags(diagOptions(common));
            SourceSet sources;
            for (const auto& f : *files) {
              std::string text;
              if (int rc = readInput(common, f, text); rc != kOk) return rc;
              checkText(inputName(f), std::move(text), sources, diags, {common.includes});
            }
            diags.print(std::cerr);
            return diags.hasErrors() ? int(kScriptError) : int(kOk);
          }};
}

}  // namespace ctl::cli
