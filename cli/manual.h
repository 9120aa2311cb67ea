// What `ctl` says about itself, made from the one CLI11 description of each command (its
// options, help strings and examples), so `ctl --help`, `ctl help COMMAND`, the man page
// (docs/ctl.1) and the bash completion cannot disagree; and what it says about the
// language, made from the statement forms themselves.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace ctl::cli {

// The command list: one line per command with its one-line description.
std::string commandList(const CLI::App& app);
// The man page, in roff (man(7)); `ctl help --man` prints it.
std::string manPage(const CLI::App& app);
// The script statements, by context: each form's usage line and what it means, read
// from the forms (compiler/sema/forms.h formDocs); `ctl help forms`.
std::string formReference();
// A bash completion script for commands and their options; `ctl help --bash-completion`.
std::string bashCompletion(const CLI::App& app);

}  // namespace ctl::cli
