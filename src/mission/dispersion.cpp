#include "ascent/mission/dispersion.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ascent/math/random.hpp"

namespace ascent::montecarlo {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The standard normal's probability of [a, b], computed on the side of the lower tail for
/// precision when both ends are above the mean.
double normal_mass(double a, double b) {
  return a > 0.0 ? normal_cdf(-a) - normal_cdf(-b) : normal_cdf(b) - normal_cdf(a);
}

}  // namespace

const char* to_string(DispersionLaw law) {
  switch (law) {
    case DispersionLaw::normal:
      return "normal";
    case DispersionLaw::uniform:
      return "uniform";
    case DispersionLaw::truncated_normal:
      return "truncated_normal";
  }
  return "?";
}


double Dispersion::quantile(double u) const {
  switch (law) {
    case DispersionLaw::normal:
      return sigma == 0.0 ? mean : mean + sigma * normal_quantile(u);
    case DispersionLaw::uniform:
      return low == high ? low : std::min(high, low + u * (high - low));
    case DispersionLaw::truncated_normal: {
      if (sigma == 0.0) return mean;
      const double alpha = (low - mean) / sigma, beta = (high - mean) / sigma;
      double z = 0.0;
      if (alpha > 0.0) {  // in the upper tail: draw −z from the mirrored law, for precision
        const double pa = normal_cdf(-beta), pb = normal_cdf(-alpha);
        z = -normal_quantile(pa + (1.0 - u) * (pb - pa));
      } else {
        const double pa = normal_cdf(alpha), pb = normal_cdf(beta);
        z = normal_quantile(pa + u * (pb - pa));
      }
      return std::clamp(mean + sigma * z, low, high);
    }
  }
  return kNaN;
}

double Dispersion::law_mean() const {
  switch (law) {
    case DispersionLaw::normal:
      return mean;
    case DispersionLaw::uniform:
      return 0.5 * (low + high);
    case DispersionLaw::truncated_normal: {
      if (sigma == 0.0) return mean;
      const double alpha = (low - mean) / sigma, beta = (high - mean) / sigma;
      const double z = normal_mass(alpha, beta);
      return mean + sigma * (normal_pdf(alpha) - normal_pdf(beta)) / z;
    }
  }
  return kNaN;
}

double Dispersion::law_sigma() const {
  switch (law) {
    case DispersionLaw::normal:
      return sigma;
    case DispersionLaw::uniform:
      return (high - low) / std::sqrt(12.0);
    case DispersionLaw::truncated_normal: {
      if (sigma == 0.0) return 0.0;
      const double alpha = (low - mean) / sigma, beta = (high - mean) / sigma;
      const double z = normal_mass(alpha, beta);
      if (!(z > 0.0)) return kNaN;
      const double pa = normal_pdf(alpha), pb = normal_pdf(beta);
      const double m = (pa - pb) / z;
      const double v = 1.0 + (alpha * pa - beta * pb) / z - m * m;
      return sigma * std::sqrt(std::max(0.0, v));
    }
  }
  return kNaN;
}

double Dispersion::centre() const {
  return law == DispersionLaw::uniform ? 0.5 * (low + high) : mean;
}

}  // namespace ascent::montecarlo
