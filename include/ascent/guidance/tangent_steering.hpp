// Linear and bilinear tangent steering, and the closed-form optimum of the linear-tangent problem.
//
// Law: tan θ(t) = (a + b τ)/(c + d τ), τ = t − t₀, θ the thrust elevation above the local horizon,
// in a vertical plane set by an azimuth (from north towards east) or by a target orbit plane's
// normal. Linear tangent: c = 1, d = 0. θ = atan2(a + b τ, c + d τ), so the law is continuous
// through θ = ±90° and valid while c + d τ > 0 (elevations in (−90°, 90°)); the direction is a unit
// vector to 2 ulp.
//
// Optimum (Bryson & Ho, Applied Optimal Control, 1975, §2.7, "minimum time to reach a given
// altitude and horizontal velocity"): flat Earth, uniform gravity g, no drag, constant thrust
// acceleration a_T > g; reach height h with horizontal speed u and vertical speed 0 in least time,
// the downrange distance free. The optimal law is tan θ = tan θ₀ − c t, and with p = tan θ the
// state is in closed form (integrals of the equations of motion in p, dt = −dp/c):
//   u(t) = (a_T/c) (asinh p₀ − asinh p)
//   v(t) = (a_T/c) (√(1+p₀²) − √(1+p²)) − g t
//   x(t) = (a_T/c²) (√(1+p₀²) − √(1+p²) − p (asinh p₀ − asinh p))
//   y(t) = (a_T/c²) ((p₀ − p)√(1+p₀²) − ½(p₀√(1+p₀²) + asinh p₀) + ½(p√(1+p²) + asinh p)) − g t²/2
// v(T) = 0 fixes p₀ given p_f in closed form (√(1+p²) is convex: the chord from p_f to p₀ of
// slope g/a_T has one other end), u(T) = u then gives T, and y(T) = h is a scalar equation in p_f
// solved by bisection to the last bit. Contract: T and the parameters to 1e-12 relative where
// 0 < g/a_T < 0.99 and the target lies within the law's reach (else DomainError).
#pragma once

#include "ascent/math/types.hpp"

namespace ascent {

/// tan θ = (a + b (t − t₀)) / (c + d (t − t₀)); linear tangent: c = 1, d = 0.
struct TangentSteeringLaw {
  double a = 0.0;
  double b = 0.0;
  double c = 1.0;
  double d = 0.0;
  double t0_s = 0.0;
};

/// The thrust elevation above the local horizon at time t (s), rad, in (−π/2, π/2] while
/// c + d τ > 0.
double tangent_elevation_rad(const TangentSteeringLaw& law, double t_s);

/// The local horizontal axes of the steering plane at a point: `up` the radial unit vector and
/// `downrange` the horizontal unit vector of the plane, both in the axes r was given in.
struct SteeringPlaneAxes {
  Vec3 up;
  Vec3 downrange;
};

/// Plane set by an azimuth (rad, from north towards east) at position r (m, any planet-centred
/// axes whose z is the spin axis); the horizon is the geocentric one (normal to r).
/// DomainError at the poles (|r × z| < 1e-9 |r|) where north is undefined.
SteeringPlaneAxes steering_axes_from_azimuth(const Vec3& r_m, double azimuth_rad);

/// Plane set by its normal n (any length; the motion is counter-clockwise about n) at position r:
/// downrange = unit(n × r). DomainError where r is along n.
SteeringPlaneAxes steering_axes_from_plane(const Vec3& r_m, const Vec3& plane_normal);

/// The unit thrust direction in the axes of `axes`: sin θ up + cos θ downrange.
Vec3 tangent_thrust_direction(const TangentSteeringLaw& law, double t_s,
                              const SteeringPlaneAxes& axes);

/// The flat-Earth minimum-time problem of Bryson & Ho §2.7.
struct LinearTangentProblem {
  double thrust_acceleration_m_s2 = 0.0;   ///< a_T, constant
  double gravity_m_s2 = kStandardGravity;  ///< g, uniform, downwards
  double height_m = 0.0;                   ///< h to reach (from rest at the origin)
  double horizontal_speed_m_s = 0.0;       ///< u to reach (vertical speed 0 at the end)
};

struct LinearTangentSolution {
  double time_s = 0.0;       ///< T, the minimum time
  double tan_theta0 = 0.0;   ///< tan θ₀
  double tan_thetaf = 0.0;   ///< tan θ(T)
  double rate_1_s = 0.0;     ///< c in tan θ = tan θ₀ − c t
  double downrange_m = 0.0;  ///< x(T)
  TangentSteeringLaw law() const { return {tan_theta0, -rate_1_s, 1.0, 0.0, 0.0}; }
};

/// Solves the problem; DomainError outside the contract above.
LinearTangentSolution solve_linear_tangent(const LinearTangentProblem& problem);

/// The closed-form state of the law tan θ = p₀ − c t from rest at the origin, at time t:
/// x, y (m), u, v (m/s). Valid for c ≠ 0.
struct LinearTangentState {
  double x_m = 0.0, y_m = 0.0, u_m_s = 0.0, v_m_s = 0.0;
};
LinearTangentState linear_tangent_state(double thrust_acceleration_m_s2, double gravity_m_s2,
                                        double tan_theta0, double rate_1_s, double t_s);

}  // namespace ascent
