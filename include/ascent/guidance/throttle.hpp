// Throttle laws for liquid engines: an acceleration limit and a dynamic-pressure limit (the
// throttle bucket), each bounded below by a minimum throttle, composed with a throttle table by
// taking the least command.
//
//  - Acceleration limit: the throttle k ∈ [k_min, 1] at which the sensed (non-gravitational)
//    acceleration along the thrust, (k F + A)/m, equals N g₀, F the full thrust and A the
//    aerodynamic force's component along the thrust (drag: negative); 1 where full thrust stays
//    below the limit. Exact (the sensed acceleration is ≤ N g₀ wherever k > k_min). Under it a
//    vacuum burn at the limit has m(t) = m₀ exp(−N g₀ t / c), c the exhaust velocity.
//  - Dynamic-pressure limit: q = ½ ρ V² is held at q_max by asking q̇ = (q_max − q)/τ, with
//    q̇ = ½ (dρ/dh) ḣ V² + ρ V V̇ and V̇ = k F_V/m + a_other (F_V the full thrust's component along
//    the air-relative velocity, a_other the rest of V̇: drag and gravity along it), solved for k
//    and clamped to [k_min, 1]. A first-order tracking law (input-output feedback linearization,
//    H. K. Khalil, Nonlinear Systems, 3rd ed., 2002, §13.2, of the throttle bucket): while
//    k ∈ (k_min, 1) it makes q → q_max exponentially and, approaching from below, without
//    overshoot (q̇ ∝ q_max − q); where k_min cannot hold q, q is exceeded.
// The laws are evaluated on the flight's state and need no memory: no allocation.
#pragma once

#include <limits>

#include "ascent/math/types.hpp"

namespace ascent {

/// Throttle that keeps the sensed acceleration along the thrust at or below
/// max_acceleration_g0 × g₀, in [min_throttle, 1].
double acceleration_limit_throttle(double full_thrust_N, double mass_kg,
                                   double aerodynamic_force_along_thrust_N,
                                   double max_acceleration_g0, double min_throttle);

/// The flight state the dynamic-pressure limit acts on.
struct DynamicPressureState {
  double air_density_kg_m3 = 0.0;
  double density_gradient_kg_m4 = 0.0;  ///< dρ/dh
  double airspeed_m_s = 0.0;            ///< V, air-relative
  double climb_rate_m_s = 0.0;          ///< ḣ
  double mass_kg = 0.0;
  double full_thrust_along_airspeed_N = 0.0;  ///< F (thrust axis · air-relative velocity unit)
  double other_airspeed_rate_m_s2 = 0.0;      ///< a_other: V̇ from drag and gravity
};

/// Throttle that holds q at or below max_dynamic_pressure_Pa with time constant time_constant_s,
/// in [min_throttle, 1].
double dynamic_pressure_limit_throttle(const DynamicPressureState& state,
                                       double max_dynamic_pressure_Pa, double time_constant_s,
                                       double min_throttle);

/// The settings of both limits; an infinite limit is off.
struct ThrottleLimits {
  double max_acceleration_g0 = std::numeric_limits<double>::infinity();
  double max_dynamic_pressure_Pa = std::numeric_limits<double>::infinity();
  double dynamic_pressure_time_constant_s = 1.0;
  double min_throttle = 0.0;
};

/// The command: the least of the table's throttle and the limits' (each limit never below
/// min_throttle; the table may command less, e.g. a shut-down).
double limited_throttle(double table_throttle, const ThrottleLimits& limits, double full_thrust_N,
                        double aerodynamic_force_along_thrust_N, const DynamicPressureState& q);

}  // namespace ascent
