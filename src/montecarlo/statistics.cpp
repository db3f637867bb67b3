#include "ascent/montecarlo/statistics.hpp"

#include <algorithm>
#include <cmath>

#include "ascent/math/types.hpp"

namespace ascent::montecarlo {

double percentile(const std::vector<double>& sorted, double p) {
  const double h = static_cast<double>(sorted.size() - 1) * p / 100.0;
  const auto lo = static_cast<std::size_t>(std::floor(h));
  if (lo + 1 >= sorted.size()) return sorted.back();
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[lo + 1] - sorted[lo]);
}

OutcomeStatistics describe(const std::vector<double>& values) {
  std::vector<double> v;
  v.reserve(values.size());
  for (double x : values)
    if (std::isfinite(x)) v.push_back(x);
  OutcomeStatistics s;
  s.count = v.size();
  if (v.empty()) return s;
  // NOTE: summed as offsets from the first value, which keeps the digits that a plain sum of
  // thousands of apogees near 3 km rounds away, and makes the mean of equal values exactly that
  // value (σ = 0 studies equal their nominal).
  const double shift = v.front();
  double sum = 0.0;
  for (double x : v) sum += x - shift;
  s.mean = shift + sum / static_cast<double>(v.size());
  if (v.size() > 1) {
    double ss = 0.0;
    for (double x : v) ss += (x - s.mean) * (x - s.mean);
    s.standard_deviation = std::sqrt(ss / static_cast<double>(v.size() - 1));
  }
  std::sort(v.begin(), v.end());
  s.min = v.front();
  s.max = v.back();
  s.p1 = percentile(v, 1.0);
  s.p5 = percentile(v, 5.0);
  s.p50 = percentile(v, 50.0);
  s.p95 = percentile(v, 95.0);
  s.p99 = percentile(v, 99.0);
  return s;
}

Covariance2 covariance(const std::vector<double>& east, const std::vector<double>& north) {
  Covariance2 c;
  const std::size_t n = std::min(east.size(), north.size());
  // NOTE: offsets from the first point, as in describe().
  double se = 0.0, sn = 0.0, shift_east = 0.0, shift_north = 0.0;
  for (std::size_t i = 0; i < n; ++i)
    if (std::isfinite(east[i]) && std::isfinite(north[i])) {
      if (c.count == 0) {
        shift_east = east[i];
        shift_north = north[i];
      }
      se += east[i] - shift_east;
      sn += north[i] - shift_north;
      ++c.count;
    }
  if (c.count == 0) return c;
  c.mean_east = shift_east + se / static_cast<double>(c.count);
  c.mean_north = shift_north + sn / static_cast<double>(c.count);
  if (c.count < 2) return c;
  double ee = 0.0, nn = 0.0, en = 0.0;
  for (std::size_t i = 0; i < n; ++i)
    if (std::isfinite(east[i]) && std::isfinite(north[i])) {
      const double de = east[i] - c.mean_east, dn = north[i] - c.mean_north;
      ee += de * de;
      nn += dn * dn;
      en += de * dn;
    }
  const double d = static_cast<double>(c.count - 1);
  c.var_east = ee / d;
  c.var_north = nn / d;
  c.cov_east_north = en / d;
  return c;
}

DispersionEllipse ellipse(const Covariance2& c, double k) {
  DispersionEllipse e;
  e.k = k;
  e.probability = 1.0 - std::exp(-0.5 * k * k);
  e.centre_east_m = c.mean_east;
  e.centre_north_m = c.mean_north;
  const double half_sum = 0.5 * (c.var_east + c.var_north);
  const double half_diff = 0.5 * (c.var_east - c.var_north);
  const double root = std::hypot(half_diff, c.cov_east_north);
  const double l1 = half_sum + root, l2 = std::max(0.0, half_sum - root);
  e.semi_major_m = k * std::sqrt(std::max(0.0, l1));
  e.semi_minor_m = k * std::sqrt(l2);
  // The major axis at angle ψ from east towards north: tan 2ψ = 2 c_en / (c_ee − c_nn).
  const double psi = 0.5 * std::atan2(2.0 * c.cov_east_north, c.var_east - c.var_north);
  double from_north = 90.0 - psi * kRadToDeg;
  from_north = std::fmod(from_north, 180.0);
  if (from_north < 0.0) from_north += 180.0;
  if (from_north >= 180.0) from_north -= 180.0;
  e.orientation_deg = from_north;
  return e;
}

bool inside(const DispersionEllipse& e, double east_m, double north_m) {
  const double theta = e.orientation_deg * kDegToRad;
  // Unit vector of the major axis (east, north) = (sin θ, cos θ).
  const double de = east_m - e.centre_east_m, dn = north_m - e.centre_north_m;
  const double a = de * std::sin(theta) + dn * std::cos(theta);
  const double b = de * std::cos(theta) - dn * std::sin(theta);
  if (e.semi_minor_m == 0.0) return b == 0.0 && std::abs(a) <= e.semi_major_m;
  const double ra = a / e.semi_major_m, rb = b / e.semi_minor_m;
  return ra * ra + rb * rb <= 1.0;
}

}  // namespace ascent::montecarlo
