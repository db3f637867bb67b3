// Dispersions: the probability law drawn for one numeric parameter of a mission file, named by its
// path in the file ("vehicle.stages[0].motors[0].thrust_scale", "launch.rail_elevation_deg"),
// as declared in the mission file's [dispersions] table (docs/montecarlo.md) and read by
// io/mission_file.hpp.
#pragma once

#include <string>

namespace ascent::montecarlo {

enum class DispersionLaw {
  normal,            ///< mean, sigma (σ ≥ 0)
  uniform,           ///< low ≤ high
  truncated_normal,  ///< normal(mean, σ) conditioned on low ≤ x ≤ high
};

const char* to_string(DispersionLaw law);

struct Dispersion {
  std::string path;  ///< the parameter's path in the mission file, key names and [index]es
  DispersionLaw law = DispersionLaw::normal;
  double mean = 0.0;   ///< normal, truncated_normal
  double sigma = 0.0;  ///< normal, truncated_normal
  double low = 0.0;    ///< uniform, truncated_normal
  double high = 0.0;   ///< uniform, truncated_normal
  int line = 0;        ///< where the entry's key is in the mission file (for messages)
  int column = 0;

  /// The value x = F⁻¹(u) of the law's quantile function at u ∈ (0, 1). σ = 0 (or low = high
  /// for a uniform law) gives the mean (low) exactly, whatever u.
  double quantile(double u) const;
  /// The law's own mean and standard deviation (for a truncated normal, of the truncated law).
  double law_mean() const;
  double law_sigma() const;
  /// A representative value used to check the path when the file is read: the mean, or the
  /// middle of [low, high].
  double centre() const;
};

}  // namespace ascent::montecarlo
