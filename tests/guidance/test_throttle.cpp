// The throttle laws (include/ascent/guidance/throttle.hpp): the acceleration limit against the
// closed form of a burn held at N g₀, m(t) = m₀ exp(−N g₀ t / c), and the dynamic-pressure limit on
// a vertical climb through an exponential atmosphere, both flown with Dormand–Prince.
#include <gtest/gtest.h>

#include <cmath>

#include "ascent/guidance/throttle.hpp"
#include "fly.hpp"

using namespace ascent;
using ascent::test_guidance::fly;

namespace {

// A vacuum burn of 100 kN, c = 3000 m/s from 5 t under a 1.5 g₀ limit (full thrust is 2.04 g₀).
struct AccelerationLimitedBurn {
  double thrust = 100e3, c = 3000.0, limit_g0 = 1.5, min_throttle = 0.3;
  void operator()(const std::array<double, 1>& m, std::array<double, 1>& dm, double) const {
    dm[0] = -acceleration_limit_throttle(thrust, m[0], 0.0, limit_g0, min_throttle) * thrust / c;
  }
};

// A vertical climb over a flat Earth (uniform g₀) through ρ = 1.225 exp(−h/7200 m) kg/m³ with drag
// C_D S = 3 m²: 1.2 MN, c = 3000 m/s, 50 t; q held at 30 kPa (unthrottled it peaks higher).
struct QLimitedClimb {
  bool limited = true;
  double thrust = 1.2e6, c = 3000.0, cd_area = 3.0, q_max = 30e3, tau = 1.0, min_throttle = 0.5;
  static double density(double h) { return 1.225 * std::exp(-h / 7200.0); }
  double throttle(const std::array<double, 3>& s) const {
    const double rho = density(s[0]), V = s[1], m = s[2];
    const double drag = 0.5 * rho * V * V * cd_area;
    DynamicPressureState q{rho, -rho / 7200.0, V, V, m, thrust, -drag / m - kStandardGravity};
    return limited ? dynamic_pressure_limit_throttle(q, q_max, tau, min_throttle) : 1.0;
  }
  void operator()(const std::array<double, 3>& s, std::array<double, 3>& ds, double) const {
    const double rho = density(s[0]), V = s[1], m = s[2];
    const double k = throttle(s);
    ds = {V, (k * thrust - 0.5 * rho * V * V * cd_area) / m - kStandardGravity, -k * thrust / c};
  }
};

// The largest q and the least throttle on a 0.05 s grid over the first 120 s.
void climb_extremes(const QLimitedClimb& f, double& q_peak, double& k_least) {
  std::array<double, 3> s{0.0, 0.0, 50e3};
  q_peak = 0.0;
  k_least = 1.0;
  QLimitedClimb g = f;
  for (int i = 0; i < 2400; ++i) {
    s = fly<3>(g, s, 0.05 * i, 0.05 * (i + 1), 1e-10);
    q_peak = std::max(q_peak, 0.5 * QLimitedClimb::density(s[0]) * s[1] * s[1]);
    k_least = std::min(k_least, f.throttle(s));
  }
}

}  // namespace

TEST(Throttle, AccelerationLimitIsExact) {
  // (k F + A)/m = N g₀ where 0.3 < k < 1; 1 below the limit; the minimum throttle binds.
  const double k = acceleration_limit_throttle(100e3, 5e3, -2e3, 1.5, 0.3);
  EXPECT_NEAR((k * 100e3 - 2e3) / 5e3, 1.5 * kStandardGravity, 1e-12);
  EXPECT_EQ(acceleration_limit_throttle(100e3, 5e3, 0.0, 3.0, 0.3), 1.0);
  EXPECT_EQ(acceleration_limit_throttle(100e3, 500.0, 0.0, 1.5, 0.3), 0.3);
  EXPECT_THROW(acceleration_limit_throttle(100e3, 5e3, 0.0, 1.5, 1.2), DomainError);
}

// m(t) = m₀ exp(−N g₀ t / c) while the limit holds (to 141 s, m = 2.5 t, throttle 0.37 > 0.3):
// to 1e-9 relative, the bound (Dormand–Prince at 1e-12 is some 1e-11 off).
TEST(Throttle, AccelerationLimitedBurnFollowsTheClosedForm) {
  AccelerationLimitedBurn f;
  std::array<double, 1> m{5e3};
  const double rate = f.limit_g0 * kStandardGravity / f.c;
  const double t_end = std::log(2.0) / rate;
  for (int i = 1; i <= 10; ++i) {
    const double t0 = t_end * (i - 1) / 10.0, t1 = t_end * i / 10.0;
    m = fly<1>(f, m, t0, t1, 1e-12);
    EXPECT_NEAR(m[0], 5e3 * std::exp(-rate * t1), 1e-9 * m[0]) << "t = " << t1;
  }
}

// Unthrottled the climb's q peaks well above 30 kPa; limited, q stays at or below it (1e-6
// relative: the integration's error on the grid) yet reaches it (within 0.1 %: the law holds q
// at the limit, not below it), and the throttle dips (the bucket) without reaching its minimum.
TEST(Throttle, DynamicPressureLimitHoldsQ) {
  QLimitedClimb free_flight;
  free_flight.limited = false;
  double q_free = 0.0, k_free = 0.0;
  climb_extremes(free_flight, q_free, k_free);
  EXPECT_GT(q_free, 1.3 * free_flight.q_max);
  QLimitedClimb limited;
  double q_peak = 0.0, k_least = 0.0;
  climb_extremes(limited, q_peak, k_least);
  EXPECT_LE(q_peak, limited.q_max * (1.0 + 1e-6));
  EXPECT_GT(q_peak, limited.q_max * (1.0 - 1e-3));
  EXPECT_LT(k_least, 0.9);
  EXPECT_GT(k_least, limited.min_throttle);
  std::printf(
      "[ throttle ] q-limited climb: peak q %.6g Pa (limit 30 kPa; %.4g Pa unthrottled), "
      "least throttle %.3f\n",
      q_peak, q_free, k_least);
}

// The command is the least of the table's and the limits'.
TEST(Throttle, CombinesWithTheTable) {
  ThrottleLimits limits;
  limits.max_acceleration_g0 = 1.5;
  limits.min_throttle = 0.3;
  DynamicPressureState q;
  q.mass_kg = 5e3;
  const double k_a = acceleration_limit_throttle(100e3, 5e3, 0.0, 1.5, 0.3);
  EXPECT_EQ(limited_throttle(1.0, limits, 100e3, 0.0, q), k_a);
  EXPECT_EQ(limited_throttle(0.5, limits, 100e3, 0.0, q), 0.5);
  EXPECT_EQ(limited_throttle(0.0, limits, 100e3, 0.0, q), 0.0);  // the table may shut down
}
