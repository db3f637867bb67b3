#include "ascent/guidance/throttle.hpp"

#include <algorithm>
#include <cmath>

namespace ascent {

namespace {

double clamp_throttle(double k, double min_throttle) {
  if (!(min_throttle >= 0.0 && min_throttle <= 1.0))
    throw DomainError("throttle: the minimum throttle must be in [0, 1]");
  return std::clamp(k, min_throttle, 1.0);
}

}  // namespace

double acceleration_limit_throttle(double full_thrust_N, double mass_kg,
                                   double aerodynamic_force_along_thrust_N,
                                   double max_acceleration_g0, double min_throttle) {
  const double F = require_finite(full_thrust_N, "thrust");
  const double m = require_finite(mass_kg, "mass");
  const double A = require_finite(aerodynamic_force_along_thrust_N, "aerodynamic force");
  if (!(m > 0.0)) throw DomainError("throttle: mass must be > 0");
  if (!(max_acceleration_g0 > 0.0))
    throw DomainError("throttle: the acceleration limit must be > 0");
  if (std::isinf(max_acceleration_g0) || !(F > 0.0)) return clamp_throttle(1.0, min_throttle);
  return clamp_throttle((max_acceleration_g0 * kStandardGravity * m - A) / F, min_throttle);
}

double dynamic_pressure_limit_throttle(const DynamicPressureState& s,
                                       double max_dynamic_pressure_Pa, double time_constant_s,
                                       double min_throttle) {
  if (!(max_dynamic_pressure_Pa > 0.0 && time_constant_s > 0.0))
    throw DomainError("throttle: the dynamic-pressure limit and its time constant must be > 0");
  const double rho = require_finite(s.air_density_kg_m3, "air density");
  const double V = require_finite(s.airspeed_m_s, "airspeed");
  const double FV = require_finite(s.full_thrust_along_airspeed_N, "thrust along airspeed");
  if (std::isinf(max_dynamic_pressure_Pa) || !(rho > 0.0 && V > 0.0 && FV > 0.0))
    return clamp_throttle(1.0, min_throttle);
  const double q = 0.5 * rho * V * V;
  const double qdot_wanted = (max_dynamic_pressure_Pa - q) / time_constant_s;
  const double qdot_density = 0.5 * require_finite(s.density_gradient_kg_m4, "density gradient") *
                              require_finite(s.climb_rate_m_s, "climb rate") * V * V;
  const double vdot_wanted = (qdot_wanted - qdot_density) / (rho * V);
  const double k =
      (vdot_wanted - require_finite(s.other_airspeed_rate_m_s2, "airspeed rate")) * s.mass_kg / FV;
  return clamp_throttle(k, min_throttle);
}

double limited_throttle(double table_throttle, const ThrottleLimits& limits, double full_thrust_N,
                        double aerodynamic_force_along_thrust_N, const DynamicPressureState& q) {
  const double k_a =
      acceleration_limit_throttle(full_thrust_N, q.mass_kg, aerodynamic_force_along_thrust_N,
                                  limits.max_acceleration_g0, limits.min_throttle);
  const double k_q =
      dynamic_pressure_limit_throttle(q, limits.max_dynamic_pressure_Pa,
                                      limits.dynamic_pressure_time_constant_s, limits.min_throttle);
  return std::min({require_finite(table_throttle, "table throttle"), k_a, k_q});
}

}  // namespace ascent
