// A fresh, empty folder of one test's own, for the tests that write files: under the
// system's temporary folder, named for the process and the running test, so tests of
// one binary run in parallel (ctest -j) never share one. It goes, with everything a
// test left in it (folders it made read-only too), when the fixture goes.
#pragma once

#include <filesystem>
#include <string>

namespace ctl::test_support {

class TestFolder {
 public:
  // <tmp>/<prefix>-<pid>-<test name>, emptied if a crashed run left it.
  explicit TestFolder(const std::string& prefix);
  ~TestFolder();
  TestFolder(const TestFolder&) = delete;
  TestFolder& operator=(const TestFolder&) = delete;

  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace ctl::test_support
