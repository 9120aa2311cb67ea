// ctl: the command-line entry point. Each subcommand is one file
// (cli/<name>_command.cpp); exit codes are in cli/command.h and the README.
#include <fmt/format.h>

#include <iostream>

#include "base/allocator.h"
#include "cli/command.h"
#include "cli/manual.h"
#include "compiler/syntax/spelling.h"

namespace {

// `ctl help [COMMAND]`, `ctl help forms`, `ctl help --man`, `ctl help --bash-completion`.
struct HelpArgs {
  std::string command;
  bool man = false, completion = false;
};

int help(const CLI::App& app, const HelpArgs& h) {
  using namespace ctl::cli;
  if (h.man) {
    std::cout << manPage(app);
    return kOk;
  }
  if (h.completion) {
    std::cout << bashCompletion(app);
    return kOk;
  }
  if (h.command.empty()) {
    std::cout << commandList(app);
    return kOk;
  }
  if (h.command == "forms") {  // the language's statements, not a command
    std::cout << formReference();
    return kOk;
  }
  std::vector<std::string> names;
  for (const CLI::App* sub : app.get_subcommands({})) {
    if (sub->get_name() == h.command) {
      std::cout << sub->help(app.get_name());
      return kOk;
    }
    names.push_back(sub->get_name());
  }
  std::string hint = ctl::closestMatch(h.command, names);
  std::cerr << fmt::format("ctl help: error: unknown command '{}'{}; see 'ctl help'\n", h.command,
                           hint.empty() ? "" : fmt::format(" (did you mean '{}'?)", hint));
  return kUsage;
}

}  // namespace

int main(int argc, char** argv) {
  ctl::base::tuneAllocator();
  using namespace ctl::cli;
  CLI::App app{"Controller: plan and render 3D animation from .ctl scene scripts"};
  app.name("ctl");  // not argv[0]: help reads the same however ctl was started
  app.set_version_flag("--version", std::string("ctl ") + CTL_VERSION);
  app.require_subcommand(1);
  app.footer("Run 'ctl help COMMAND' for a command's options and examples.");
  Common common;
  std::vector<Command> commands = {
      addCheckCommand(app, common),      addFmtCommand(app, common),
      addCompileCommand(app, common),    addPlotCommand(app, common),
      addStatusCommand(app, common),     addInfoCommand(app, common),
      addRenderCommand(app, common),     addPlanCommand(app, common),
      addStoryboardCommand(app, common), addVideoCommand(app, common),
      addPencilCommand(app, common),     addCatalogueCommand(app, common),
      addExportCommand(app, common),     addFarmCommand(app, common),
      addWatchCommand(app, common),      addPreviewCommand(app, common),
      addLspCommand(app, common),
  };
  HelpArgs helpArgs;
  CLI::App* helpSub = app.add_subcommand("help", "Show the command list, or one command's help");
  helpSub->add_option("COMMAND", helpArgs.command,
                      "The command to explain, or 'forms' for the script statements");
  helpSub->add_flag("--man", helpArgs.man, "Print the man page (roff), as installed as ctl(1)");
  helpSub->add_flag("--bash-completion", helpArgs.completion, "Print the bash completion script");
  helpSub->footer(
      "Examples:\n  ctl help\n  ctl help render\n  ctl help forms\n  ctl help --man | man -l -");
  commands.push_back({helpSub, [&] { return help(app, helpArgs); }});

  // Bare `ctl`: the command list (CLI11 alone would only say a command is required).
  if (argc == 1) {
    std::cout << commandList(app);
    return kOk;
  }
  // "ctl frob": name the unknown command (CLI11 would only say one is required).
  if (argc > 1 && argv[1][0] != '-') {
    std::vector<std::string> names;
    for (const auto& c : commands) names.push_back(c.app->get_name());
    if (std::find(names.begin(), names.end(), argv[1]) == names.end()) {
      std::string hint = ctl::closestMatch(argv[1], names);
      std::cerr << fmt::format("ctl: error: unknown command '{}'{}; see 'ctl help'\n", argv[1],
                               hint.empty() ? "" : fmt::format(" (did you mean '{}'?)", hint));
      return kUsage;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e) == 0 ? kOk : kUsage;
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e) == 0 ? kOk : kUsage;
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e) == 0 ? kOk : kUsage;
  } catch (const CLI::ParseError& e) {
    // The library's own messages in the one form every command's errors take.
    for (const auto& c : commands)
      if (c.app->parsed()) common.command = c.app->get_name();
    return usage(common, e.what());
  }
  for (const auto& c : commands)
    if (c.app->parsed()) {
      common.command = c.app->get_name();
      return c.run();
    }
  return kUsage;
}
