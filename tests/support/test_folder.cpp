#include "tests/support/test_folder.h"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

namespace ctl::test_support {
namespace fs = std::filesystem;
namespace {

// Removes `dir` and what is in it, making its folders writable first (a test's
// read-only folder would stop a user other than root from removing what is inside).
void removeAll(const fs::path& dir) {
  std::error_code ec;
  fs::permissions(dir, fs::perms::owner_all, fs::perm_options::add, ec);
  for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::end(it);
       it.increment(ec))
    if (it->is_directory(ec) && !it->is_symlink(ec))
      fs::permissions(it->path(), fs::perms::owner_all, fs::perm_options::add, ec);
  fs::remove_all(dir, ec);
}

}  // namespace

TestFolder::TestFolder(const std::string& prefix) {
  const auto* test = testing::UnitTest::GetInstance()->current_test_info();
  path_ = fs::temp_directory_path() /
          fmt::format("{}-{}-{}", prefix, ::getpid(), test ? test->name() : "outside-a-test");
  removeAll(path_);
  fs::create_directories(path_);
}

TestFolder::~TestFolder() {
  removeAll(path_);
}

}  // namespace ctl::test_support
