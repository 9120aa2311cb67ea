// ctl: the command-line entry point. Each subcommand is one file
// (cli/<name>_command.cpp); exit codes are in cli/command.h and the README.
#include <fmt/format.h>

#include <iostream>

#include "cli/command.h"
#include "compiler/syntax/spelling.h"

int main(int argc, char** argv) {
  using namespace ctl::cli;
  CLI::App app{"Controller: plan and render 3D animation from .ctl scene scripts"};
  app.set_version_flag("--version", std::string("ctl ") + CTL_VERSION);
  app.require_subcommand(1);
  Common common;
  std::vector<Command> commands = {
      addCheckCommand(app, common),      addFmtCommand(app, common),
      addCompileCommand(app, common),    addPlotCommand(app, common),
      addStatusCommand(app, common),     addInfoCommand(app, common),
      addRenderCommand(app, common),     addPlanCommand(app, common),
      addStoryboardCommand(app, common), addVideoCommand(app, common),
      addPencilCommand(app, common),     addCatalogueCommand(app, common),
      addFarmCommand(app, common),
  };
  // "ctl frob": name the unknown command (CLI11 would only say one is required).
  if (argc > 1 && argv[1][0] != '-') {
    std::vector<std::string> names;
    for (const auto& c : commands) names.push_back(c.app->get_name());
    if (std::find(names.begin(), names.end(), argv[1]) == names.end()) {
      std::string hint = ctl::closestMatch(argv[1], names);
      std::cerr << fmt::format("ctl: error: unknown command '{}'{}; see 'ctl --help'\n", argv[1],
                               hint.empty() ? "" : fmt::format(" (did you mean '{}'?)", hint));
      return kUsage;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int rc = app.exit(e);
    return rc == 0 ? kOk : kUsage;
  }
  for (const auto& c : commands)
    if (c.app->parsed()) return c.run();
  return kUsage;
}
