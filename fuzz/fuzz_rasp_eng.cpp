// libFuzzer harness for the RASP .eng motor reader, ascent::io::read_rasp_eng.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "ascent/io/rasp_eng.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = ascent::fuzz::write_input(data, size, "motor.eng");
  try {
    const ascent::io::RaspMotor motor = ascent::io::read_rasp_eng(file);
    // What the reader promises of an accepted curve: as many thrusts as times, times strictly
    // increasing and finite.
    if (motor.time_s.size() != motor.thrust_N.size()) std::abort();
    for (std::size_t i = 0; i < motor.time_s.size(); ++i) {
      if (!std::isfinite(motor.time_s[i]) || !std::isfinite(motor.thrust_N[i])) std::abort();
      if (i > 0 && !(motor.time_s[i] > motor.time_s[i - 1])) std::abort();
    }
    (void)motor.total_impulse_Ns();
  } catch (const ascent::io::InputError&) {
  }
  return 0;
}
