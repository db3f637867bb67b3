// libFuzzer harness for the numeric CSV reader, ascent::io::read_numeric_csv, in both header modes.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "ascent/io/csv.hpp"
#include "fuzz_input.hpp"

namespace {

// What the reader promises of a table it returns: every row as wide as the header, finite
// values, a line and a column for every field.
void check(const ascent::io::NumericTable& t) {
  if (t.line_of_row.size() != t.rows.size() || t.column_of_field.size() != t.rows.size())
    std::abort();
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    if (t.rows[r].size() != t.columns.size() || t.column_of_field[r].size() != t.columns.size())
      std::abort();
    for (const double v : t.rows[r])
      if (!std::isfinite(v)) std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = ascent::fuzz::write_input(data, size, "table.csv");
  try {
    check(ascent::io::read_numeric_csv(file));
  } catch (const ascent::io::InputError&) {
  }
  try {
    const auto t = ascent::io::read_numeric_csv(file, {"mach", "cd"},
                                                ascent::io::HeaderMode::optional);
    check(t);
    ascent::io::require_strictly_increasing(t, 0, file);
  } catch (const ascent::io::InputError&) {
  }
  return 0;
}
