// io::open_input and io::read_text_file (include/ascent/io/text_file.hpp): a file's exact bytes,
// and the one set of messages for a file that cannot be read, naming the kind of file.
#include "ascent/io/text_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "../support/scratch_directory.hpp"
#include "ascent/io/input_error.hpp"

namespace {

namespace fs = std::filesystem;
using ascent::io::InputError;

class TextFile : public ::testing::Test {
 protected:
  fs::path write(const std::string& name, const std::string& bytes) const {
    return scratch_.write(name, bytes);
  }
  static std::string message_of(const fs::path& p, const char* what) {
    try {
      (void)ascent::io::read_text_file(p, what);
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), p);
      EXPECT_EQ(e.line(), 0);
      return e.message();
    }
    return "no error";
  }
  ascent::test_support::ScratchDirectory scratch_{"text_file"};
  const fs::path& dir_ = scratch_.path();
};

TEST_F(TextFile, ReadsEveryByteAsWritten) {
  // NOTE: binary: CR LF, a NUL and bytes above 127 come back unchanged.
  const std::string bytes = std::string("a,b\r\n1,2\n") + '\0' + "\xEF\xBB\xBF end";
  EXPECT_EQ(ascent::io::read_text_file(write("bytes.txt", bytes)), bytes);
  EXPECT_EQ(ascent::io::read_text_file(write("empty.txt", "")), "");
  std::string large(3'000'001, 'x');
  large.back() = '\n';
  EXPECT_EQ(ascent::io::read_text_file(write("large.txt", large)), large);
}

TEST_F(TextFile, NamesTheKindOfFileItCannotOpen) {
  EXPECT_EQ(message_of(dir_ / "absent.toml", "mission file"),
            "cannot open mission file: no such file");
  EXPECT_EQ(message_of(dir_, "file"), "cannot open file: it is a directory");
  EXPECT_THROW((void)ascent::io::open_input(dir_ / "absent.csv"), InputError);
  using ascent::io::Unreadable;
  EXPECT_EQ(ascent::io::why_unreadable(dir_ / "absent.csv"), Unreadable::missing);
  EXPECT_EQ(ascent::io::why_unreadable(dir_), Unreadable::directory);
  EXPECT_EQ(ascent::io::why_unreadable(write("readable.csv", "")), Unreadable::no);
  std::ifstream in = ascent::io::open_input(write("present.csv", "x\n"));
  std::string line;
  EXPECT_TRUE(std::getline(in, line));
  EXPECT_EQ(line, "x");
}

}  // namespace
