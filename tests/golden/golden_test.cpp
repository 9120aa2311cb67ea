// Runs every golden script through the real `ctl` binary and compares what it
// prints (stdout and stderr together) and its exit code with NAME.expected.
// CTL_UPDATE_GOLDEN=1 rewrites the expectations instead (review with git diff).
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace {

struct Case {
  std::string command;  // the folder: check, compile, fmt, …
  fs::path script;
};

// How a case shows in test listings (else gtest prints the struct's bytes).
void PrintTo(const Case& c, std::ostream* os) {
  *os << c.command << "/" << c.script.filename().string();
}

std::vector<Case> cases() {
  std::vector<Case> out;
  for (const auto& dir : fs::directory_iterator(CTL_GOLDEN_DIR)) {
    if (!dir.is_directory()) continue;
    for (const auto& f : fs::directory_iterator(dir.path()))
      if (f.path().extension() == ".ctl") out.push_back({dir.path().filename().string(), f.path()});
  }
  std::sort(out.begin(), out.end(),
            [](const Case& a, const Case& b) { return a.script < b.script; });
  return out;
}

// Extra arguments for a case: a first line `// args: …`.
std::string argsOf(const fs::path& script) {
  std::ifstream in(script);
  std::string line;
  std::getline(in, line);
  const std::string tag = "// args:";
  if (line.rfind(tag, 0) == 0) return line.substr(tag.size());
  return "";
}

std::string run(const Case& c, int& status) {
  // The compiled table is the golden output: to standard output, not beside the script.
  const std::string toStdout = c.command == "compile" ? "-o -" : "";
  std::string cmd =
      fmt::format("cd '{}' && '{}' {} {} {} '{}' 2>&1", c.script.parent_path().string(), CTL_BINARY,
                  c.command, toStdout, argsOf(c.script), c.script.filename().string());
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  size_t n;
  while (p && (n = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  int rc = p ? pclose(p) : -1;
  status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  // The checkout's own path (a failed import lists the stdlib's parent) is shown as
  // <source>, so that an expectation holds in every checkout.
  const std::string source = CTL_SOURCE_DIR;
  for (size_t at = out.find(source); at != std::string::npos; at = out.find(source, at))
    out.replace(at, source.size(), "<source>");
  return out;
}

class Golden : public testing::TestWithParam<Case> {};

TEST_P(Golden, OutputAndExitCode) {
  const Case& c = GetParam();
  int status = 0;
  std::string actual = fmt::format("exit: {}\n", 0);
  std::string output = run(c, status);
  actual = fmt::format("exit: {}\n{}", status, output);
  fs::path expected = c.script;
  expected.replace_extension(".expected");
  if (std::getenv("CTL_UPDATE_GOLDEN")) {
    std::ofstream(expected, std::ios::binary) << actual;
    GTEST_SKIP() << "updated " << expected;
  }
  std::ifstream in(expected, std::ios::binary);
  ASSERT_TRUE(in) << "missing " << expected << " (run with CTL_UPDATE_GOLDEN=1 to create it)";
  std::stringstream want;
  want << in.rdbuf();
  EXPECT_EQ(want.str(), actual) << "script: " << c.script;
}

std::string caseName(const testing::TestParamInfo<Case>& info) {
  std::string n = info.param.command + "_" + info.param.script.stem().string();
  std::replace_if(
      n.begin(), n.end(), [](char ch) { return !std::isalnum(static_cast<unsigned char>(ch)); },
      '_');
  return n;
}

INSTANTIATE_TEST_SUITE_P(Scripts, Golden, testing::ValuesIn(cases()), caseName);

}  // namespace
