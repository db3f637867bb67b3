// A tabulated atmosphere read from a CSV file (columns altitude_m, temperature_K, pressure_Pa,
// density_kg_m3; heights strictly increasing, at least two rows, every value > 0). Errors name
// the file, line and column (InputError).
#pragma once

#include <filesystem>

#include "ascent/environment/atmosphere.hpp"

namespace ascent::io {

TabulatedAtmosphere read_tabulated_atmosphere(const std::filesystem::path& file);

}  // namespace ascent::io
