// io::ResultFile and io::FolderLock (include/ascent/io/result_file.hpp): result files written whole
// or not at all, never through a symbolic link, and one run at a time in an output folder.
#include "ascent/io/result_file.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "../support/scratch_directory.hpp"
#include "ascent/io/input_error.hpp"

namespace {

namespace fs = std::filesystem;
using ascent::io::InputError;

std::vector<std::string> entries(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

class ResultFiles : public ::testing::Test {
 protected:
  ascent::test_support::ScratchDirectory scratch_{"result_file"};
  const fs::path& dir_ = scratch_.path();
};

TEST_F(ResultFiles, AFileAppearsOnlyWhenComplete) {
  const fs::path p = dir_ / "summary.json";
  {
    ascent::io::ResultFile f(p);
    f.write("{}", 2);
    EXPECT_FALSE(fs::exists(p));  // under its temporary name until commit()
    EXPECT_EQ(entries(dir_).size(), 1u);
    f.commit();
  }
  EXPECT_EQ(slurp(p), "{}");
  EXPECT_EQ(entries(dir_), std::vector<std::string>{"summary.json"});
  // Not committed (a failure part-way): the temporary goes, the earlier file stays.
  {
    ascent::io::ResultFile f(p);
    f.write("[", 1);
  }
  EXPECT_EQ(slurp(p), "{}");
  EXPECT_EQ(entries(dir_), std::vector<std::string>{"summary.json"});
}

TEST_F(ResultFiles, NeverWritesThroughASymbolicLink) {
  // Before: the result files were opened with fopen(name, "wb"), which follows a planted link.
  const fs::path victim = scratch_.write("victim.txt", "precious");
  fs::create_symlink(victim, dir_ / "events.csv");
  try {
    ascent::io::write_result_file(dir_ / "events.csv", "x");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), dir_ / "events.csv");
    EXPECT_EQ(e.message(),
              "is a symbolic link: ascent never writes through one (remove it, or "
              "choose another output folder)");
  }
  EXPECT_EQ(slurp(victim), "precious");
}

TEST_F(ResultFiles, OneLockHolderAtATime) {
  // Before: nothing kept two runs out of one folder.
  std::optional<ascent::io::FolderLock> first(std::in_place, dir_);
  try {
    const ascent::io::FolderLock second(dir_);
    ADD_FAILURE() << "a second lock was granted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), dir_);
    EXPECT_NE(e.message().find("in use by another ascent run"), std::string::npos);
  }
  first.reset();
  EXPECT_NO_THROW(ascent::io::FolderLock again(dir_));
}

}  // namespace
