// The cut-off conditions of an orbit-insertion burn, from the orbit wanted.
//
// An orbit given by its periapsis and apoapsis heights (or semi-major axis and eccentricity) above
// a reference radius, its inclination and, optionally, its ascending node, becomes the cut-off
// state of the guidance law: a radius r_c (the periapsis by default), the speed there from the vis
// viva law v² = μ (2/r_c − 1/a), the flight-path angle from the angular momentum h = √(μ a (1−e²)),
// cos γ = h/(r_c v) (γ ≥ 0: cut-off on the way from periapsis to apoapsis), and the plane's unit
// normal n = (sin i sin Ω, −sin i cos Ω, cos i) in inertial axes whose z is the spin axis and x the
// node's reference direction (Vallado, Fundamentals of Astrodynamics and Applications, 4th ed.,
// 2013, §2.5–2.6). Without a node, Ω is chosen so that the plane contains the given position, of
// the two such planes the one nearer the given velocity's (sin(Ω − α) = −tan φ cot i, α and φ the
// position's right ascension and geocentric latitude): that needs i ≥ |φ| (else DomainError, no
// dog-leg). Exact up to rounding (1e-15 relative).
#pragma once

#include <optional>

#include "ascent/math/types.hpp"

namespace ascent {

/// The orbit to insert into. Heights are above reference_radius_m.
struct OrbitGoal {
  double periapsis_height_m = 0.0;
  double apoapsis_height_m = 0.0;
  double inclination_rad = 0.0;
  std::optional<double> ascending_node_rad;  ///< right ascension of the node; none: free
  std::optional<double> cutoff_height_m;     ///< none: cut-off at periapsis
  double reference_radius_m = 6378137.0;
  double mu_m3_s2 = 3.986004418e14;

  /// The goal given by semi-major axis (m) and eccentricity instead of the apsis heights.
  static OrbitGoal from_elements(double semi_major_axis_m, double eccentricity,
                                 double inclination_rad, double reference_radius_m,
                                 double mu_m3_s2);
};

/// The cut-off state the guidance flies to.
struct CutoffTarget {
  double radius_m = 0.0;
  double speed_m_s = 0.0;
  double flight_path_angle_rad = 0.0;
  Vec3 plane_normal_icp = Vec3::UnitZ();  ///< unit, along the target orbit's angular momentum
};

/// The cut-off target of `goal`; the vehicle's inertial position and velocity choose the node
/// when the goal leaves it free. DomainError: apoapsis below periapsis, periapsis at or below the
/// reference radius, a cut-off height outside [periapsis, apoapsis], an inclination outside
/// [0, π] or below the position's latitude (node free).
CutoffTarget cutoff_target(const OrbitGoal& goal, const Vec3& r_icp_m, const Vec3& v_icp_m_s);

}  // namespace ascent
