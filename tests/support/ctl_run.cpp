#include "tests/support/ctl_run.h"

#include <fmt/format.h>
#include <sys/wait.h>

#include <cstdio>

namespace ctl::test_support {

CtlOutcome runCtl(const std::filesystem::path& dir, const std::string& binary,
                  const std::string& args) {
  const std::string cmd = fmt::format("cd '{}' && '{}' {} 2>&1", dir.string(), binary, args);
  CtlOutcome r;
  FILE* p = ::popen(cmd.c_str(), "r");
  char buf[4096];
  size_t n;
  while (p && (n = std::fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  const int rc = p ? ::pclose(p) : -1;
  r.status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  return r;
}

}  // namespace ctl::test_support
