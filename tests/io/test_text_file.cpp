// io::open_input and io::read_text_file (include/ascent/io/text_file.hpp): a file's exact bytes,
// and the one set of messages for a file that cannot be read, naming the kind of file.
#include "ascent/io/text_file.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>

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

TEST_F(TextFile, ReadsOnlyRegularFilesAndSaysWhatElseItFound) {
  // Before: /dev/zero read without end (2 GB in 8 s), a FIFO blocked forever, a loop of links
  // said "no such file".
  EXPECT_EQ(message_of("/dev/zero", "file"),
            "cannot open file: not a regular file but a character device");
  const fs::path fifo = dir_ / "fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(message_of(fifo, "data file"), "cannot open data file: not a regular file but a FIFO");
  fs::create_symlink(dir_ / "b", dir_ / "a");
  fs::create_symlink(dir_ / "a", dir_ / "b");
  EXPECT_EQ(message_of(dir_ / "a", "mission file"),
            "cannot open mission file: a loop of symbolic links");
  using ascent::io::Unreadable;
  EXPECT_EQ(ascent::io::why_unreadable(fifo), Unreadable::not_regular);
  EXPECT_EQ(ascent::io::why_unreadable(dir_ / "a"), Unreadable::link_loop);
  // A link to a regular file is followed.
  fs::create_symlink(write("target.csv", "x\n"), dir_ / "link.csv");
  EXPECT_EQ(ascent::io::read_text_file(dir_ / "link.csv"), "x\n");
}

TEST_F(TextFile, RefusesAFileAboveTheSizeLimit) {
  // Before: any size was read whole into memory.
  const fs::path big = write("big.toml", "");
  fs::resize_file(big, ascent::io::kMaxInputBytes + 1);  // sparse: no disk used
  EXPECT_EQ(message_of(big, "mission file"),
            "cannot open mission file: larger than the 64 MiB limit for input files (67108865 "
            "bytes)");
  EXPECT_EQ(ascent::io::why_unreadable(big), ascent::io::Unreadable::too_large);
  const fs::path small = write("small.csv", "0123456789A");
  try {
    (void)ascent::io::read_text_file(small, "file", 10);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.message(),
              "cannot open file: larger than the 10 bytes limit for input files (11 "
              "bytes)");
  }
  EXPECT_EQ(ascent::io::read_text_file(small, "file", 11), "0123456789A");
}

}  // namespace
