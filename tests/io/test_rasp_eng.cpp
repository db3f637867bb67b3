// Tests of the RASP .eng motor reader: the Calisto motor (RocketPy's Cesaroni M1670), comment
// handling, the implicit (0, 0) point, and one test per error with its exact message.
#include "ascent/io/rasp_eng.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "../support/scratch_directory.hpp"

namespace {

namespace fs = std::filesystem;
using ascent::io::InputError;
using ascent::io::RaspMotor;
using ascent::io::read_rasp_eng;

const fs::path kDataDir = ASCENT_TEST_DATA_DIR;

// Each test writes its files into a fresh directory of its own.
class RaspEng : public ::testing::Test {
 protected:
  void TearDown() override {
    // NOTE: an unreadable file of a test must be made removable again.
    std::error_code ec;
    fs::permissions(dir_ / "unreadable.eng", fs::perms::owner_all, ec);
  }

  fs::path write(const std::string& name, const std::string& text) const {
    return scratch_.write(name, text);
  }

  // The message of the InputError that reading `text` throws, or a note that none was thrown.
  std::string error_of(const std::string& text) const {
    return error_of_file(write("motor.eng", text));
  }
  static std::string error_of_file(const fs::path& p) {
    try {
      read_rasp_eng(p);
    } catch (const InputError& e) {
      return e.what();
    }
    return "no error";
  }
  // "FILE:LINE:COLUMN: error: " for motor.eng.
  std::string at(int line, int column) const {
    return (dir_ / "motor.eng").string() + ":" + std::to_string(line) + ":" +
           std::to_string(column) + ": error: ";
  }

  ascent::test_support::ScratchDirectory scratch_{"rasp_eng"};
  const fs::path& dir_ = scratch_.path();
};

const std::string kHeader = "M1670-BS 75 757 0 3.101 5.231 CTI\n";

// ---------------------------------------------------------------------------------------------
// Good files

TEST_F(RaspEng, ParsesCalistoMotor) {
  const RaspMotor m = read_rasp_eng(kDataDir / "motors" / "Cesaroni_M1670.eng");
  EXPECT_EQ(m.name, "M1670-BS");
  EXPECT_EQ(m.delays, "0");
  EXPECT_EQ(m.manufacturer, "CTI");
  EXPECT_DOUBLE_EQ(m.diameter_m, 0.075);
  EXPECT_DOUBLE_EQ(m.length_m, 0.757);
  EXPECT_DOUBLE_EQ(m.propellant_mass_kg, 3.101);
  EXPECT_DOUBLE_EQ(m.total_mass_kg, 5.231);
  // 15 points in the file, the first at 0.055 s, so (0, 0) is prepended.
  ASSERT_EQ(m.time_s.size(), 16u);
  ASSERT_EQ(m.thrust_N.size(), 16u);
  EXPECT_EQ(m.time_s[0], 0.0);
  EXPECT_EQ(m.thrust_N[0], 0.0);
  EXPECT_EQ(m.time_s[1], 0.055);
  EXPECT_EQ(m.thrust_N[1], 100.0);
  EXPECT_EQ(m.time_s[6], 0.5);
  EXPECT_EQ(m.thrust_N[6], 1950.0);
  EXPECT_EQ(m.thrust_N.back(), 0.0);
  EXPECT_DOUBLE_EQ(m.burn_time_s(), 3.9);
  // /work/shared/reference/calisto/README.md: 6026.35 N·s with the (0 s, 0 N) point.
  EXPECT_NEAR(m.total_impulse_Ns(), 6026.35, 0.01);
}

TEST_F(RaspEng, CommentsBlankLinesTabsCrlfAndBom) {
  const fs::path p = write("commented.eng",
                           "\xEF\xBB\xBF; Test motor\r\n"
                           ";   with a comment block\r\n"
                           "\r\n"
                           "  K100\t29  300 5-10-P\t0.5 1.2 Acme ; header comment\r\n"
                           "; data begins\r\n"
                           "   0.5   100 ; trailing comment\r\n"
                           "\r\n"
                           "\t1.0\t+200;no space before the comment\r\n"
                           "   ;indented comment line\r\n"
                           "   1.5e0   1e2\r\n"
                           "   2.0   0\r\n"
                           "; trailing comment block\r\n");
  const RaspMotor m = read_rasp_eng(p);
  EXPECT_EQ(m.name, "K100");
  EXPECT_EQ(m.delays, "5-10-P");
  EXPECT_EQ(m.manufacturer, "Acme");
  EXPECT_DOUBLE_EQ(m.diameter_m, 0.029);
  EXPECT_DOUBLE_EQ(m.length_m, 0.3);
  EXPECT_DOUBLE_EQ(m.propellant_mass_kg, 0.5);
  EXPECT_DOUBLE_EQ(m.total_mass_kg, 1.2);
  EXPECT_EQ(m.time_s, (std::vector<double>{0.0, 0.5, 1.0, 1.5, 2.0}));
  EXPECT_EQ(m.thrust_N, (std::vector<double>{0.0, 100.0, 200.0, 100.0, 0.0}));
  // 25 + 75 + 75 + 25 = 200 N·s.
  EXPECT_DOUBLE_EQ(m.total_impulse_Ns(), 200.0);
  EXPECT_DOUBLE_EQ(m.burn_time_s(), 2.0);
}

TEST_F(RaspEng, FirstPointAtZeroIsKeptWithoutPrepending) {
  // A file that starts at 0 s (with nonzero thrust) is taken as it is: no second point at 0 s.
  const RaspMotor m = read_rasp_eng(write("zero.eng",
                                          "A8 18 70 3-5 0.0033 0.0163 Estes\n"
                                          "0 10\n"
                                          "1 10\n"
                                          "1.5 0\n"));
  EXPECT_EQ(m.time_s, (std::vector<double>{0.0, 1.0, 1.5}));
  EXPECT_EQ(m.thrust_N, (std::vector<double>{10.0, 10.0, 0.0}));
  EXPECT_DOUBLE_EQ(m.total_impulse_Ns(), 12.5);
}

TEST_F(RaspEng, PluggedDelayAndNoFinalZeroAreAccepted) {
  const RaspMotor m = read_rasp_eng(write("plugged.eng",
                                          "H128 29 194 P 0.094 0.206 AT\n"
                                          "0.1 150\n"
                                          "1.5 120\n"));
  EXPECT_EQ(m.delays, "P");
  EXPECT_EQ(m.time_s, (std::vector<double>{0.0, 0.1, 1.5}));
  EXPECT_DOUBLE_EQ(m.burn_time_s(), 1.5);
}

TEST_F(RaspEng, EmptyMotorHasZeroImpulseAndBurnTime) {
  const RaspMotor m;
  EXPECT_EQ(m.total_impulse_Ns(), 0.0);
  EXPECT_EQ(m.burn_time_s(), 0.0);
}

// ---------------------------------------------------------------------------------------------
// Errors: the file

TEST_F(RaspEng, ErrorMissingFile) {
  const fs::path p = dir_ / "nope.eng";
  EXPECT_EQ(error_of_file(p), p.string() + ": error: cannot open file: no such file");
}

TEST_F(RaspEng, ErrorDirectory) {
  EXPECT_EQ(error_of_file(dir_), dir_.string() + ": error: cannot open file: it is a directory");
}

TEST_F(RaspEng, ErrorUnreadableFile) {
  const fs::path p = write("unreadable.eng", kHeader + "1 0\n");
  fs::permissions(p, fs::perms::none);
  if (std::ifstream(p)) GTEST_SKIP() << "running with permission to read any file (root?)";
  EXPECT_EQ(error_of_file(p), p.string() + ": error: cannot open file for reading");
}

TEST_F(RaspEng, ErrorNoHeader) {
  EXPECT_EQ(error_of("; only comments\n\n   \n;\n"),
            (dir_ / "motor.eng").string() +
                ": error: empty file: expected a RASP header line (name diameter_mm length_mm "
                "delays propellant_mass_kg total_mass_kg manufacturer)");
  EXPECT_EQ(error_of(""), (dir_ / "motor.eng").string() +
                              ": error: empty file: expected a RASP header line (name "
                              "diameter_mm length_mm delays propellant_mass_kg total_mass_kg "
                              "manufacturer)");
}

// ---------------------------------------------------------------------------------------------
// Errors: the header

TEST_F(RaspEng, ErrorHeaderTooFewFields) {
  // The column is just after the last field, where the missing one would start.
  EXPECT_EQ(error_of("; c\nM1670 75 757 0 3.101 5.231   ; no maker\n1 0\n"),
            at(2, 27) +
                "expected 7 header fields (name diameter_mm length_mm delays propellant_mass_kg "
                "total_mass_kg manufacturer), found 6: missing manufacturer");
  EXPECT_EQ(error_of("M1670 75\n1 0\n"),
            at(1, 9) +
                "expected 7 header fields (name diameter_mm length_mm delays propellant_mass_kg "
                "total_mass_kg manufacturer), found 2: missing length_mm");
}

TEST_F(RaspEng, ErrorHeaderTooManyFields) {
  EXPECT_EQ(error_of("M1670 75 757 0 3.101 5.231 Cesaroni Technology\n1 0\n"),
            at(1, 37) +
                "expected 7 header fields (name diameter_mm length_mm delays propellant_mass_kg "
                "total_mass_kg manufacturer), found 8");
}

TEST_F(RaspEng, ErrorHeaderNonNumericDiameter) {
  EXPECT_EQ(error_of("M1670 75mm 757 0 3.101 5.231 CTI\n1 0\n"),
            at(1, 7) + "expected a number for header field diameter_mm, found '75mm'");
}

TEST_F(RaspEng, ErrorHeaderNonNumericLength) {
  EXPECT_EQ(error_of("M1670 75 long 0 3.101 5.231 CTI\n1 0\n"),
            at(1, 10) + "expected a number for header field length_mm, found 'long'");
}

TEST_F(RaspEng, ErrorHeaderNonNumericPropellantMass) {
  // A common slip: the fields swapped, the delays where the propellant mass belongs.
  EXPECT_EQ(error_of("M1670 75 757 3.101 0-10 5.231 CTI\n1 0\n"),
            at(1, 20) + "expected a number for header field propellant_mass_kg, found '0-10'");
}

TEST_F(RaspEng, ErrorHeaderNonNumericTotalMass) {
  EXPECT_EQ(error_of("M1670 75 757 0 3.101 5,231 CTI\n1 0\n"),
            at(1, 22) + "expected a number for header field total_mass_kg, found '5,231'");
}

TEST_F(RaspEng, ErrorHeaderNonFiniteValue) {
  EXPECT_EQ(
      error_of("M1670 75 757 0 nan 5.231 CTI\n1 0\n"),
      at(1, 16) + "expected a finite number for header field propellant_mass_kg, found 'nan'");
}

TEST_F(RaspEng, ErrorHeaderNegativeMass) {
  EXPECT_EQ(error_of("M1670 75 757 0 -3.101 5.231 CTI\n1 0\n"),
            at(1, 16) + "header field propellant_mass_kg must not be negative, found -3.101");
  EXPECT_EQ(error_of("M1670 75 757 0 0 -1 CTI\n1 0\n"),
            at(1, 18) + "header field total_mass_kg must not be negative, found -1");
}

TEST_F(RaspEng, ErrorHeaderNegativeDiameter) {
  EXPECT_EQ(error_of("M1670 -75 757 0 3.101 5.231 CTI\n1 0\n"),
            at(1, 7) + "header field diameter_mm must not be negative, found -75");
}

TEST_F(RaspEng, ErrorHeaderTotalMassBelowPropellantMass) {
  // The masses swapped.
  EXPECT_EQ(error_of("M1670 75 757 0 5.231 3.101 CTI\n1 0\n"),
            at(1, 22) +
                "header field total_mass_kg (3.101) must not be less than propellant_mass_kg "
                "(5.231): the total mass is the loaded motor, propellant included");
}

// ---------------------------------------------------------------------------------------------
// Errors: the data points

TEST_F(RaspEng, ErrorDataLineWithOneField) {
  EXPECT_EQ(error_of(kHeader + "0.1 100\n  0.5 ; thrust forgotten\n1 0\n"),
            at(3, 6) + "expected 2 fields (time_s thrust_N), found 1");
}

TEST_F(RaspEng, ErrorDataLineWithThreeFields) {
  EXPECT_EQ(error_of(kHeader + "0.1 100\n0.5 1950 2000\n1 0\n"),
            at(3, 10) + "expected 2 fields (time_s thrust_N), found 3");
}

TEST_F(RaspEng, ErrorSecondMotorInFile) {
  EXPECT_EQ(error_of(kHeader + "0.1 100\n3.9 0\n;\nH128 29 194 P 0.094 0.206 AT\n0.1 150\n"),
            at(5, 9) +
                "expected 2 fields (time_s thrust_N), found 7 (a second motor header? a file "
                "holds one motor)");
}

TEST_F(RaspEng, ErrorNonNumericTime) {
  EXPECT_EQ(error_of(kHeader + "0.1 100\n0.5s 1950\n1 0\n"),
            at(3, 1) + "expected a number for time_s, found '0.5s'");
}

TEST_F(RaspEng, ErrorNonNumericThrust) {
  EXPECT_EQ(error_of(kHeader + "0.1 100\n0.5 0x7A0\n1 0\n"),
            at(3, 5) + "expected a number for thrust_N, found '0x7A0'");
}

TEST_F(RaspEng, ErrorNaNThrust) {
  EXPECT_EQ(error_of(kHeader + "0.1 100\n0.5 NaN\n1 0\n"),
            at(3, 5) + "expected a finite number for thrust_N, found 'NaN'");
}

TEST_F(RaspEng, ErrorInfiniteTime) {
  EXPECT_EQ(error_of(kHeader + "0.1 100\ninf 0\n"),
            at(3, 1) + "expected a finite number for time_s, found 'inf'");
  EXPECT_EQ(error_of(kHeader + "0.1 100\n1e999 0\n"),
            at(3, 1) + "expected a finite number for time_s, found '1e999'");
}

TEST_F(RaspEng, ErrorNegativeThrust) {
  EXPECT_EQ(error_of(kHeader + "0.1 100\n0.5 -2\n1 0\n"),
            at(3, 5) + "thrust_N must not be negative, found -2");
}

TEST_F(RaspEng, ErrorNegativeTime) {
  EXPECT_EQ(error_of(kHeader + "-0.1 100\n1 0\n"),
            at(2, 1) + "time_s must not be negative, found -0.1");
}

TEST_F(RaspEng, ErrorTimeNotIncreasing) {
  EXPECT_EQ(error_of(kHeader + "0.1 100\n; c\n0.5 1950\n  0.5 2000\n1 0\n"),
            at(5, 3) +
                "time_s must be strictly increasing: 0.5 is not greater than the previous time 0.5 "
                "on line 4");
  EXPECT_EQ(error_of(kHeader + "0.1 100\n0.5 1950\n0.3 2000\n1 0\n"),
            at(4, 1) +
                "time_s must be strictly increasing: 0.3 is not greater than the previous time 0.5 "
                "on line 3");
}

TEST_F(RaspEng, ErrorNoDataPoints) {
  EXPECT_EQ(error_of("; c\n" + kHeader + "; no points\n\n"),
            (dir_ / "motor.eng").string() +
                ":2: error: no data points after the header: expected lines 'time_s thrust_N'");
}

TEST_F(RaspEng, ErrorCurveEndsAtTimeZero) {
  EXPECT_EQ(error_of(kHeader + "  0 100\n"),
            at(2, 3) +
                "the thrust curve ends at time 0: the last point's time is the burn time and must "
                "be positive");
}

}  // namespace
