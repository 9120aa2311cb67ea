// ctl lsp: the language server, over standard input and output (lsp/stdio_loop.h).
#include <unistd.h>

#include "cli/command.h"
#include "lsp/stdio_loop.h"

namespace ctl::cli {

Command addLspCommand(CLI::App& app, Common& common) {
  auto* sub = app.add_subcommand(
      "lsp", "Serve the Language Server Protocol on standard input and output, for editors");
  auto debounce = std::make_shared<int>(150);
  sub->add_option("-I,--include", common.includes, "Also look for imports in this folder");
  sub->add_option("--debounce", *debounce,
                  "Milliseconds a document must be quiet before its diagnostics are published")
      ->capture_default_str()
      ->check(CLI::Range(0, 10000));
  sub->footer(
      "An editor starts it and talks to it on standard input and output; setup for each\n"
      "editor is in docs/editors.md, \"The language server\".\n"
      "Examples:\n  ctl lsp\n  ctl lsp -I shared/models --debounce 300");
  return {sub, [debounce, &common] {
            lsp::ServerOptions options;
            options.check.searchPath = common.includes;
            options.debounce = std::chrono::milliseconds(*debounce);
            return lsp::serve(STDIN_FILENO, STDOUT_FILENO, options);
          }};
}

}  // namespace ctl::cli
