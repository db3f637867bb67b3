// Tests of the numeric CSV reader: what it accepts, and every error's exact text
// (FILE:LINE:COLUMN: error: MESSAGE, 1-based, the column of the offending field's first character).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "../support/scratch_directory.hpp"
#include "ascent/io/csv.hpp"

namespace ascent::io {
namespace {

class CsvReader : public ::testing::Test {
 protected:
  std::filesystem::path write(const std::string& text, const std::string& name = "t.csv") {
    return scratch_.write(name, text);
  }

  // The what() of the InputError that reading `p` throws ("no error" if none).
  static std::string error_of(const std::filesystem::path& p,
                              const std::vector<std::string>& required = {},
                              HeaderMode mode = HeaderMode::required) {
    try {
      (void)read_numeric_csv(p, required, mode);
    } catch (const InputError& e) {
      return e.what();
    }
    return "no error";
  }

  test_support::ScratchDirectory scratch_{"csv"};
  const std::filesystem::path& dir_ = scratch_.path();
};

// ------------------------------------------------------------------------------------------------
// Accepted input.

TEST_F(CsvReader, ReadsHeaderRowsLinesAndColumns) {
  const auto p = write(
      "# drag curve\n"
      "\n"
      "mach, cd   # power off\n"
      "0.0, 0.45\n"
      "  0.5 ,\t0.47\n"
      "# comment between rows\n"
      "1.2,+5e-1\n");
  const NumericTable t = read_numeric_csv(p, {"mach", "cd"});
  ASSERT_EQ(t.columns, (std::vector<std::string>{"mach", "cd"}));
  EXPECT_EQ(t.header_line, 3);
  ASSERT_EQ(t.rows.size(), 3u);
  EXPECT_EQ(t.rows[0], (std::vector<double>{0.0, 0.45}));
  EXPECT_EQ(t.rows[1], (std::vector<double>{0.5, 0.47}));
  EXPECT_EQ(t.rows[2], (std::vector<double>{1.2, 0.5}));
  EXPECT_EQ(t.line_of_row, (std::vector<int>{4, 5, 7}));
  EXPECT_EQ(t.column_of_field[1], (std::vector<int>{3, 9}));  // "  0.5 ,\t0.47"
  EXPECT_EQ(t.index_of("cd"), 1u);
  EXPECT_EQ(t.index_of("nope"), NumericTable::npos);
  EXPECT_EQ(t.column("cd"), (std::vector<double>{0.45, 0.47, 0.5}));
  EXPECT_EQ(t.column(0), (std::vector<double>{0.0, 0.5, 1.2}));
  EXPECT_THROW((void)t.column(2), std::out_of_range);
  EXPECT_THROW((void)t.column("nope"), std::out_of_range);
}

TEST_F(CsvReader, AcceptsCrlfBomQuotedNamesAndNumberForms) {
  const auto p = write("\xEF\xBB\xBF\"time_s\",\"thrust_N\"\r\n0,1e3\r\n.5,5.\r\n-1.5E+2,-0\r\n");
  const NumericTable t = read_numeric_csv(p, {"time_s", "thrust_N"});
  EXPECT_EQ(t.columns, (std::vector<std::string>{"time_s", "thrust_N"}));
  ASSERT_EQ(t.rows.size(), 3u);
  EXPECT_EQ(t.rows[0], (std::vector<double>{0.0, 1000.0}));
  EXPECT_EQ(t.rows[1], (std::vector<double>{0.5, 5.0}));
  EXPECT_EQ(t.rows[2], (std::vector<double>{-150.0, 0.0}));
  EXPECT_EQ(t.column_of_field[0], (std::vector<int>{1, 3}));
}

TEST_F(CsvReader, OptionalHeaderReadsHeaderlessRocketPyDragCurve) {
  const auto p = write("0.0,0.45\n0.5,0.47\n");
  const NumericTable t = read_numeric_csv(p, {"mach", "cd"}, HeaderMode::optional);
  EXPECT_EQ(t.columns, (std::vector<std::string>{"mach", "cd"}));
  EXPECT_EQ(t.header_line, 0);
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.line_of_row, (std::vector<int>{1, 2}));
  EXPECT_EQ(t.rows[1], (std::vector<double>{0.5, 0.47}));
  // With a header the optional mode behaves like the required one.
  const auto q = write("mach,cd\n0.0,0.45\n", "h.csv");
  EXPECT_EQ(read_numeric_csv(q, {"mach", "cd"}, HeaderMode::optional).rows.size(), 1u);
  // Without required columns the headerless columns get generic names.
  EXPECT_EQ(read_numeric_csv(p, {}, HeaderMode::optional).columns,
            (std::vector<std::string>{"column_1", "column_2"}));
}

// ------------------------------------------------------------------------------------------------
// Each error, with its exact text.

TEST_F(CsvReader, MissingFile) {
  const auto p = dir_ / "absent.csv";
  EXPECT_EQ(error_of(p), p.string() + ": error: cannot open file: no such file");
  try {
    (void)read_numeric_csv(p);
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), p);
    EXPECT_EQ(e.line(), 0);
    EXPECT_EQ(e.column(), 0);
    EXPECT_EQ(e.message(), "cannot open file: no such file");
  }
}

TEST_F(CsvReader, DirectoryInsteadOfFile) {
  EXPECT_EQ(error_of(dir_), dir_.string() + ": error: cannot open file: it is a directory");
}

TEST_F(CsvReader, UnreadableFile) {
  if (::geteuid() == 0) GTEST_SKIP() << "root reads files whatever their permissions";
  const auto p = write("a,b\n1,2\n");
  std::filesystem::permissions(p, std::filesystem::perms::none);
  EXPECT_EQ(error_of(p), p.string() + ": error: cannot open file for reading");
  std::filesystem::permissions(p, std::filesystem::perms::owner_all);
}

TEST_F(CsvReader, EmptyFile) {
  auto p = write("");
  EXPECT_EQ(
      error_of(p, {"mach", "cd"}),
      p.string() + ": error: empty file: expected a header line naming the columns (mach, cd)");
  p = write("# only a comment\n\n   \n");
  EXPECT_EQ(error_of(p),
            p.string() + ": error: empty file: expected a header line naming the columns");
}

TEST_F(CsvReader, HeaderWithoutData) {
  const auto p = write("# comment\nmach,cd\n\n");
  EXPECT_EQ(error_of(p), p.string() + ":2: error: no data rows after the header");
}

TEST_F(CsvReader, TooManyFields) {
  const auto p = write("mach,cd\n0.1,0.4\n0.2,0.5,9\n");
  EXPECT_EQ(error_of(p),
            p.string() + ":3:9: error: expected 2 fields (as in the header on line 1), found 3");
}

TEST_F(CsvReader, TooFewFields) {
  // The column is just past the end of the line, where the missing field would start.
  const auto p = write("mach,cd\n0.1,0.4\n0.2   \n");
  EXPECT_EQ(error_of(p),
            p.string() + ":3:4: error: expected 2 fields (as in the header on line 1), found 1");
}

TEST_F(CsvReader, FieldNotANumber) {
  const auto p = write("mach,cd\n0.1,0.4\n0.2, abc\n");
  EXPECT_EQ(error_of(p), p.string() + ":3:6: error: expected a number, found 'abc'");
  const auto q = write("mach,cd\n0.1,0x1p3\n", "hex.csv");
  EXPECT_EQ(error_of(q), q.string() + ":2:5: error: expected a number, found '0x1p3'");
  const auto r = write("mach,cd\n0.1,\"0.4\"\n", "quoted.csv");
  EXPECT_EQ(error_of(r), r.string() + ":2:5: error: expected a number, found '\"0.4\"'");
}

TEST_F(CsvReader, EmptyField) {
  const auto p = write("mach,cd\n0.1,,\n");
  EXPECT_EQ(error_of(p),
            p.string() + ":2:6: error: expected 2 fields (as in the header on line 1), found 3");
  const auto q = write("mach,cd\n , 0.4\n", "e.csv");
  EXPECT_EQ(error_of(q), q.string() + ":2:1: error: expected a number, found an empty field");
}

TEST_F(CsvReader, NaNAndInfinity) {
  auto p = write("mach,cd\n0.1,nan\n");
  EXPECT_EQ(error_of(p), p.string() + ":2:5: error: expected a finite number, found 'nan'");
  p = write("mach,cd\n-Infinity,0.4\n");
  EXPECT_EQ(error_of(p), p.string() + ":2:1: error: expected a finite number, found '-Infinity'");
  p = write("mach,cd\n0.1, +inf\n");
  EXPECT_EQ(error_of(p), p.string() + ":2:6: error: expected a finite number, found '+inf'");
  p = write("mach,cd\n1e400,0.4\n");
  EXPECT_EQ(error_of(p), p.string() + ":2:1: error: number out of the range of a double: '1e400'");
}

TEST_F(CsvReader, MissingRequiredColumn) {
  const auto p = write("# header on line 2\nmach, cl\n0.1,0.4\n");
  EXPECT_EQ(error_of(p, {"mach", "cd"}),
            p.string() + ":2: error: missing required column 'cd' (found: mach, cl)");
}

TEST_F(CsvReader, NumbersWhereTheHeaderMustBe) {
  const auto p = write("0.0,0.45\n0.5,0.47\n");
  EXPECT_EQ(error_of(p, {"mach", "cd"}),
            p.string() +
                ":1:1: error: expected a header line naming the columns (mach, cd), found numbers");
}

TEST_F(CsvReader, HeaderlessWrongFieldCount) {
  const auto p = write("0.0,0.45,7\n");
  EXPECT_EQ(error_of(p, {"mach", "cd"}, HeaderMode::optional),
            p.string() +
                ":1:10: error: expected 2 fields (mach, cd) in a file without a header, found 3");
}

TEST_F(CsvReader, BadHeaderNames) {
  auto p = write("mach,,cd\n1,2,3\n");
  EXPECT_EQ(error_of(p), p.string() + ":1:6: error: empty column name in the header");
  p = write("mach, cd, mach\n1,2,3\n");
  EXPECT_EQ(error_of(p), p.string() + ":1:11: error: duplicate column name 'mach'");
}

TEST_F(CsvReader, RequireStrictlyIncreasing) {
  const auto p = write("time_s,thrust_N\n0,10\n0.5,20\n# gap\n0.5,30\n");
  const NumericTable t = read_numeric_csv(p);
  require_strictly_increasing(t, 1, p);  // thrust increases
  try {
    require_strictly_increasing(t, 0, p);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              p.string() +
                  ":5:1: error: column 'time_s' must be strictly increasing: 0.5 is not "
                  "greater than 0.5 on line 3");
    EXPECT_EQ(e.line(), 5);
    EXPECT_EQ(e.column(), 1);
  }
  const auto q = write("a, b\n1, 3\n2, 2.5\n", "dec.csv");
  try {
    require_strictly_increasing(read_numeric_csv(q), 1, q);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              q.string() +
                  ":3:4: error: column 'b' must be strictly increasing: 2.5 is not "
                  "greater than 3 on line 2");
  }
  EXPECT_THROW(require_strictly_increasing(t, 2, p), std::out_of_range);
}

// ------------------------------------------------------------------------------------------------
// Helpers.

TEST(CsvParseFiniteDouble, AcceptsDecimalNumbersOnly) {
  double v = -1.0;
  for (const char* ok : {"1", "-2.5", "+3e-4", ".5", "5.", "1E3", "+.25", "0", "-0"})
    EXPECT_TRUE(parse_finite_double(ok, v)) << ok;
  EXPECT_TRUE(parse_finite_double("+3e-4", v));
  EXPECT_EQ(v, 3e-4);
  for (const char* bad : {"", "+", "-", "+-1", "1e", "0x10", "nan", "inf", "-inf", "1,0", " 1",
                          "1 ", "1 2", "e5", "1e400", "abc"})
    EXPECT_FALSE(parse_finite_double(bad, v)) << bad;
  v = 7.0;
  EXPECT_FALSE(parse_finite_double("nan", v));
  EXPECT_EQ(v, 7.0);  // untouched on failure
}

}  // namespace
}  // namespace ascent::io
