#include "ascent/io/atmosphere_table.hpp"

#include <array>
#include <string>
#include <vector>

#include "ascent/io/csv.hpp"
#include "ascent/io/input_error.hpp"
#include "ascent/math/number_text.hpp"

namespace ascent::io {

TabulatedAtmosphere read_tabulated_atmosphere(const std::filesystem::path& file) {
  static const std::vector<std::string> kColumns = {"altitude_m", "temperature_K", "pressure_Pa",
                                                    "density_kg_m3"};
  const NumericTable table = read_numeric_csv(file, kColumns);
  if (table.rows.size() < 2)
    throw InputError(file, table.line_of_row.front(), 0,
                     "a tabulated atmosphere needs at least 2 data rows, found 1");
  std::array<std::size_t, 4> idx{};
  for (std::size_t c = 0; c < 4; ++c) idx[c] = table.index_of(kColumns[c]);
  require_strictly_increasing(table, idx[0], file);
  const char* const kWhat[4] = {"", "temperature_K must be > 0", "pressure_Pa must be > 0",
                                "density_kg_m3 must be > 0"};
  for (std::size_t r = 0; r < table.rows.size(); ++r)
    for (std::size_t c = 1; c < 4; ++c)
      if (!(table.rows[r][idx[c]] > 0.0))
        throw InputError(file, table.line_of_row[r], table.column_of_field[r][idx[c]],
                         std::string(kWhat[c]) + ", found " + format_number(table.rows[r][idx[c]]));
  return TabulatedAtmosphere(table.column(idx[0]), table.column(idx[1]), table.column(idx[2]),
                             table.column(idx[3]));
}

}  // namespace ascent::io
