// A test fixture that reads and flies missions given as mission-file text, each written to a
// scratch folder of the test's own (so that messages name a file, line and column).
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "ascent/io/input_error.hpp"
#include "ascent/io/mission_file.hpp"
#include "ascent/simulation/simulation.hpp"
#include "scratch_directory.hpp"

namespace ascent::test_support {

class MissionTextTest : public ::testing::Test {
 protected:
  explicit MissionTextTest(const std::string& prefix) : scratch_(prefix) {}
  MissionSettings read(const std::string& text, const std::string& name = "mission.toml") {
    return io::read_mission(scratch_.write(name, text));
  }
  FlightResult fly(const std::string& text, const std::string& name = "mission.toml") {
    return simulate(read(text, name));
  }
  /// The reader's message for `text` (written as bad.toml), or "" where it reads.
  std::string error_of(const std::string& text) {
    try {
      (void)read(text, "bad.toml");
    } catch (const io::InputError& e) {
      return e.what();
    }
    return "";
  }
  ScratchDirectory scratch_;
};

}  // namespace ascent::test_support
