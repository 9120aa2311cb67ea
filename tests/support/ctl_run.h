// Running the built `ctl` as a user would, for the end-to-end tests: a command line in a
// folder, its exit status and everything it printed.
#pragma once

#include <filesystem>
#include <string>

namespace ctl::test_support {

struct CtlOutcome {
  int status = -1;  // the exit status; -1 when it did not exit (a signal)
  std::string out;  // stdout and stderr together
};

// `BINARY ARGS` run by /bin/sh in `dir` (ARGS is shell text: quote paths yourself).
CtlOutcome runCtl(const std::filesystem::path& dir, const std::string& binary,
                  const std::string& args);

}  // namespace ctl::test_support
