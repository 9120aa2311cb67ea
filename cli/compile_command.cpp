// ctl compile FILE [-o TABLE]: plan the motion and write the animation table.
#include <fmt/format.h>

#include <iostream>

#include "cli/command.h"

namespace ctl::cli {

Command addCompileCommand(CLI::App& app, Common& common) {
  auto* sub = app.add_subcommand("compile", "Plan the motion and write the animation table");
  auto file = std::make_shared<std::string>();
  auto output = std::make_shared<std::string>();
  sub->add_option("FILE", *file, "The script")->required();
  sub->add_option("-o,--output", *output, "Table file to write (default: standard output)");
  addCommonFlags(sub, common);
  return {sub, [file, output, &common] {
            int status = kOk;
            auto t = loadTable(*file, common, status);
            if (!t) return status;
            std::string text = table::write(*t);
            return writeOutput(output->empty() ? "-" : *output, text);
          }};
}

}  // namespace ctl::cli
