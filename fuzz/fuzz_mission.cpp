// libFuzzer harness for the mission reader: ascent::io::read_mission on a TOML file, and the
// Monte Carlo reader (MissionDocument) where the file has [dispersions].
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "ascent/io/mission_file.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = ascent::fuzz::write_input(data, size, "mission.toml");
  try {
    ascent::io::read_mission(file);
  } catch (const ascent::io::InputError&) {
    return 0;  // refused with a located message: the expected outcome of most inputs
  }
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  if (text.find("[dispersions]") != std::string_view::npos) {
    try {
      const ascent::io::MissionDocument document(file);
      (void)document.nominal();
    } catch (const ascent::io::InputError&) {
    }
  }
  return 0;
}
