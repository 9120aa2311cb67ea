// ctl: the command-line entry point. Each subcommand is one file
// (cli/<name>_command.cpp); exit codes are in cli/command.h and the README.
#include "cli/command.h"

int main(int argc, char** argv) {
  using namespace ctl::cli;
  CLI::App app{"Controller: plan and render 3D animation from .ctl scene scripts"};
  app.set_version_flag("--version", std::string("ctl ") + CTL_VERSION);
  app.require_subcommand(1);
  Common common;
  std::vector<Command> commands = {
      addCheckCommand(app, common),
      addFmtCommand(app, common),
      addCompileCommand(app, common),
      addPlotCommand(app, common),
      addStatusCommand(app, common),
      addInfoCommand(app, common),
      addPlanCommand(app, common),
      addStoryboardCommand(app, common),
      addVideoCommand(app, common),
      addPencilCommand(app, common),
  };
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
