#include "ascent/guidance/tangent_steering.hpp"

#include <cmath>

namespace ascent {

double tangent_elevation_rad(const TangentSteeringLaw& law, double t_s) {
  const double tau = t_s - law.t0_s;
  return std::atan2(law.a + law.b * tau, law.c + law.d * tau);
}

SteeringPlaneAxes steering_axes_from_azimuth(const Vec3& r_m, double azimuth_rad) {
  const double r = require_finite(r_m, "position").norm();
  const Vec3 up = r_m / r;
  const Vec3 east_unnormalized = Vec3::UnitZ().cross(up);
  const double s = east_unnormalized.norm();
  if (!(s > 1e-9)) throw DomainError("steering azimuth: undefined at the poles");
  const Vec3 east = east_unnormalized / s;
  const Vec3 north = up.cross(east);
  return {up, std::sin(azimuth_rad) * east + std::cos(azimuth_rad) * north};
}

SteeringPlaneAxes steering_axes_from_plane(const Vec3& r_m, const Vec3& plane_normal) {
  const Vec3 up = require_finite(r_m, "position").normalized();
  const Vec3 along = require_finite(plane_normal, "plane normal").cross(up);
  const double s = along.norm();
  if (!(s > 1e-12 * plane_normal.norm()))
    throw DomainError("steering plane: the position is along the plane's normal");
  return {up, along / s};
}

Vec3 tangent_thrust_direction(const TangentSteeringLaw& law, double t_s,
                              const SteeringPlaneAxes& axes) {
  const double tau = t_s - law.t0_s;
  const double num = law.a + law.b * tau, den = law.c + law.d * tau;
  const double h = std::hypot(num, den);
  return (num / h) * axes.up + (den / h) * axes.downrange;
}

LinearTangentState linear_tangent_state(double a, double g, double p0, double c, double t) {
  const double p = p0 - c * t;
  const double s0 = std::sqrt(1.0 + p0 * p0), s = std::sqrt(1.0 + p * p);
  const double ash = std::asinh(p0) - std::asinh(p);
  LinearTangentState st;
  st.u_m_s = a / c * ash;
  st.v_m_s = a / c * (s0 - s) - g * t;
  st.x_m = a / (c * c) * (s0 - s - p * ash);
  st.y_m = a / (c * c) *
               ((p0 - p) * s0 - 0.5 * (p0 * s0 + std::asinh(p0)) + 0.5 * (p * s + std::asinh(p))) -
           0.5 * g * t * t;
  return st;
}

namespace {

// For tan θ_f = pf: the tan θ₀ of the chord of √(1+p²) of slope k = g/a_T from pf (v(T) = 0),
// and T from u(T) = u. Returns the height reached.
double height_reached(const LinearTangentProblem& pb, double pf, LinearTangentSolution& out) {
  const double a = pb.thrust_acceleration_m_s2, k = pb.gravity_m_s2 / a;
  const double m = std::sqrt(1.0 + pf * pf) - k * pf;
  const double p0 = 2.0 * k * m / (1.0 - k * k) - pf;
  const double T = pb.horizontal_speed_m_s * (p0 - pf) / (a * (std::asinh(p0) - std::asinh(pf)));
  const double c = (p0 - pf) / T;
  const LinearTangentState end = linear_tangent_state(a, pb.gravity_m_s2, p0, c, T);
  out = {T, p0, pf, c, end.x_m};
  return end.y_m;
}

}  // namespace

LinearTangentSolution solve_linear_tangent(const LinearTangentProblem& pb) {
  const double a = require_finite(pb.thrust_acceleration_m_s2, "thrust acceleration");
  const double g = require_finite(pb.gravity_m_s2, "gravity");
  if (!(g > 0.0 && a > 0.0 && g / a < 0.99))
    throw DomainError("linear tangent: needs 0 < g < 0.99 a_T");
  if (!(require_finite(pb.height_m, "height") > 0.0 &&
        require_finite(pb.horizontal_speed_m_s, "horizontal speed") > 0.0))
    throw DomainError("linear tangent: the height and the horizontal speed must be > 0");
  const double k = g / a;
  // NOTE: at tan θ_f = k/√(1−k²) the chord degenerates to a point: θ constant with a_T sin θ = g,
  // height 0. Going down in asinh(tan θ_f) the height grows; the first crossing of h is the root.
  const double w_star = std::asinh(k / std::sqrt(1.0 - k * k));
  LinearTangentSolution s;
  double w_hi = w_star - 1e-3, w_lo = w_hi;
  double y_hi = height_reached(pb, std::sinh(w_hi), s) - pb.height_m, y_lo = y_hi;
  for (int i = 0; i < 400 && y_lo < 0.0; ++i) {
    w_hi = w_lo;
    y_hi = y_lo;
    w_lo -= 0.05;
    y_lo = height_reached(pb, std::sinh(w_lo), s) - pb.height_m;
  }
  if (!(y_hi < 0.0 && y_lo >= 0.0))
    throw DomainError("linear tangent: the height cannot be reached with this horizontal speed");
  for (int i = 0; i < 200 && w_hi - w_lo > 1e-15 * std::max(1.0, std::abs(w_lo)); ++i) {
    const double w = 0.5 * (w_lo + w_hi);
    (height_reached(pb, std::sinh(w), s) - pb.height_m < 0.0 ? w_hi : w_lo) = w;
  }
  height_reached(pb, std::sinh(0.5 * (w_lo + w_hi)), s);
  return s;
}

}  // namespace ascent
