// Gravitation models: uniform, inverse-square and zonal (J2, J3, J4). Gravitation only — the
// centrifugal term of a rotating frame is a separate quantity (centrifugal_acceleration below).
//
// References:
//  - Zonal potential U = μ/r [1 − Σ_{n=2..4} J_n (a/r)^n P_n(sin δ)] with δ the geocentric
//  latitude;
//    Cartesian accelerations as in Vallado, "Fundamentals of Astrodynamics and Applications", 4th
//    ed., 2013, eq. 8-31 (J2) and the J3/J4 terms of §8.7; NESC NASA/TM-2015-218675 Vol. II for J2.
//  - Seed 1 (Tewari 2007, lecture 21): g_c = μ/r² [1 − 1.5 J2 (a/r)² (3 sin²δ − 1)] inward and
//    g_δ = −3 μ J2 a² sin δ cos δ / r⁴ northward; generalised here to J3, J4 from the same
//    potential: g_c = μ/r² [1 − Σ (n+1) J_n (a/r)^n P_n],  g_δ = −μ/r² Σ J_n (a/r)^n P_n'(sin δ)
//    cos δ.
//  - Seed 2 §1: uniform gravity g0 along −z of a flat Earth, optionally g0 R²/(R + z)².
//
// Positions are planet-centred, in any axes whose z is the spin axis (ICP or PCPF: the field is
// axisymmetric, so the same function serves both). For a flat planet the position is (east, north,
// up) from a point on the surface. Accuracy: the closed forms to rounding (≈1e-15 relative).
#pragma once

#include "ascent/environment/planet.hpp"
#include "ascent/math/types.hpp"

namespace ascent {

enum class GravitationKind {
  uniform,  ///< constant magnitude g0: along −z on a flat planet, along −r̂ on a round one
  inverse_square,  ///< μ/r² along −r̂ (on a flat planet: g0 R²/(R+z)² along −z, seed 2 §1.1)
  zonal,           ///< μ/r² with the planet's J2, J3, J4
};

/// Seed 1's decomposition: g_c points to the planet centre, g_δ northward (along +δ̂ of LVLH z).
struct GravitationComponents {
  double radial_inward_m_s2 = 0.0;  ///< g_c
  double north_m_s2 = 0.0;          ///< g_δ
};

class Gravitation {
 public:
  Gravitation() = default;
  /// kind uniform uses planet.surface_gravity_m_s2 on a flat planet and μ/a² on a round one.
  Gravitation(const Planet& planet, GravitationKind kind);

  /// Acceleration, m/s², in the axes of r. r in metres, |r| > 0 for round planets. Throws
  /// DomainError for non-finite r or r = 0. Hot path: no allocation.
  Vec3 acceleration(const Vec3& r_m) const;
  /// Seed-1 components (m/s²) at position r (m, round planets only).
  GravitationComponents components(const Vec3& r_m) const;
  /// The same at radius r (m, > 0) and geocentric latitude δ given by sin δ and cos δ ≥ 0, for a
  /// caller that already holds them (the flight-path right-hand side): no norm, no hypot. Throws
  /// DomainError as components() does.
  GravitationComponents components_at(double radius_m, double sin_latitude,
                                      double cos_latitude) const;
  /// Potential U (m²/s²), with g = ∇U, zero at infinity (round planets); U = −g z on a flat one.
  double potential(const Vec3& r_m) const;

  GravitationKind kind() const { return kind_; }

 private:
  GravitationKind kind_ = GravitationKind::inverse_square;
  bool flat_ = false;
  double gm_ = 3.986004418e14;
  double a_ = 6378137.0;
  double g0_ = kStandardGravity;
  double j2_ = 0.0, j3_ = 0.0, j4_ = 0.0;
};

/// Centrifugal acceleration −ω × (ω × r) of the planet-fixed frame, m/s², in PCPF axes.
Vec3 centrifugal_acceleration(const Planet& planet, const Vec3& r_pcpf_m);

}  // namespace ascent
