// ctl compile FILE [-o TABLE]: plan the motion and write the animation table. Without -o the
// table goes beside the script as NAME.table (the terminal is no place for a table); -o -
// writes it to standard output, as does a script read from standard input.
#include <fmt/format.h>

#include <filesystem>
#include <iostream>

#include "cli/command.h"

namespace ctl::cli {

Command addCompileCommand(CLI::App& app, Common& common) {
  auto* sub = app.add_subcommand("compile", "Plan the motion and write the animation table");
  auto file = std::make_shared<std::string>();
  auto output = std::make_shared<std::string>();
  sub->add_option("FILE", *file, "The script; - reads it from standard input")->required();
  sub->add_option("-o,--output", *output,
                  "Table file to write (default: NAME.table beside the script; - for standard "
                  "output)");
  sub->footer(
      "Examples:\n"
      "  ctl compile examples/procession.ctl\n"
      "  ctl compile examples/procession.ctl -o out/procession.table\n"
      "  ctl compile examples/procession.ctl -o - | less");
  addCommonFlags(sub, common);
  return {sub, [file, output, &common] {
            int status = kOk;
            auto t = loadTable(*file, common, status);
            if (!t) return status;
            std::string text = table::write(*t);
            std::string path = *output;
            if (path.empty())
              path = *file == "-"
                         ? "-"
                         : std::filesystem::path(*file).replace_extension(".table").string();
            if (path == *file && path != "-")
              return usage(common, fmt::format("'{}' is the input", path));
            if (int rc = writeOutput(common, path, text); rc != kOk) return rc;
            if (common.verbose && path != "-")
              std::cerr << fmt::format("ctl compile: wrote '{}' ({} rows)\n", path, t->rows.size());
            return int(kOk);
          }};
}

}  // namespace ctl::cli
