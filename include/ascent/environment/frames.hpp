// Reference frames of seed 1 (Tewari 2007, lecture 21, §3.1) and geodetic coordinates.
//
//  ICP   inertial, planet-centred: z along the spin axis; x through longitude 0 at t = 0.
//  PCPF  planet-centred, planet-fixed: rotates about z at ω; coincides with ICP at t = 0.
//  LVLH  local vertical / local horizontal at the vehicle: x up (radial, geocentric), y east,
//        z north. Seed-1 vectors without a frame suffix are in LVLH.
//  SRV   wind axes: x along the air-relative velocity, x–z in the local vertical plane, z down.
//  SRP   thrust axes: from SRV by ε about y, then μ about the new z (seed eq. 10).
//  NED / ENU  geodetic local axes (normal to the ellipsoid), used for initial conditions and
//  output.
//
// Naming: C_b_a transforms components from frame a into frame b: v_b = C_b_a v_a.
// Geodetic conversions use GeographicLib::Geocentric (Karney 2011; Vermeille 2002 for the reverse),
// accurate to a few nm anywhere, poles and ±180° included, for heights from −(a − b) to beyond the
// Moon.
#pragma once

#include <GeographicLib/Geocentric.hpp>

#include "ascent/environment/planet.hpp"
#include "ascent/math/rotation.hpp"
#include "ascent/math/types.hpp"

namespace ascent {

/// Seed eq. 9: LVLH → SRV, for velocity azimuth A (from north towards east) and elevation φ.
inline Mat3 C_srv_lvlh(double azimuth_rad, double flight_path_angle_rad) {
  return C2(flight_path_angle_rad - 0.5 * kPi) * C1(-azimuth_rad);
}

/// Seed eq. 10: SRV → SRP, for the thrust's vertical deflection ε and lateral deflection μ.
inline Mat3 C_srp_srv(double epsilon_rad, double mu_rad) { return C3(mu_rad) * C2(epsilon_rad); }

/// PCPF → LVLH at geocentric latitude δ and longitude l: C2(−δ) C3(l). Its transpose is the
/// (corrected) matrix of seed eq. 20, whose third column reads (−sin δ cos l, −sin δ sin l, cos δ).
inline Mat3 C_lvlh_pcpf(double geocentric_latitude_rad, double longitude_rad) {
  return C2(-geocentric_latitude_rad) * C3(longitude_rad);
}

/// PCPF → NED at geodetic latitude φ and longitude λ.
Mat3 C_ned_pcpf(double geodetic_latitude_rad, double longitude_rad);
/// PCPF → ENU at geodetic latitude φ and longitude λ.
Mat3 C_enu_pcpf(double geodetic_latitude_rad, double longitude_rad);

/// ICP → PCPF at time t (s) after the epoch when they coincide: C3(ω t).
inline Mat3 C_pcpf_icp(const Planet& planet, double time_s) {
  return C3(planet.rotation_rate_rad_s * time_s);
}

/// Angular velocity of PCPF relative to ICP, in either frame (it lies along the common z axis).
inline Vec3 planet_angular_velocity(const Planet& planet) {
  return Vec3(0.0, 0.0, planet.rotation_rate_rad_s);
}

/// Geodetic coordinates: latitude normal to the ellipsoid, longitude east, height above it.
struct Geodetic {
  double latitude_rad = 0.0;   ///< geodetic, [−π/2, π/2]
  double longitude_rad = 0.0;  ///< east positive, (−π, π]
  double height_m = 0.0;       ///< above the ellipsoid (the sphere; the plane z = 0 if flat)
};

/// The local geodetic vertical at a point: height and the sines and cosines of its geodetic
/// latitude and longitude — all the ENU axes need, without trigonometric calls.
struct LocalVertical {
  double height_m = 0.0;
  double sin_latitude = 0.0, cos_latitude = 1.0;
  double sin_longitude = 0.0, cos_longitude = 1.0;

  static LocalVertical of(const Geodetic& g) {
    return {g.height_m, std::sin(g.latitude_rad), std::cos(g.latitude_rad),
            std::sin(g.longitude_rad), std::cos(g.longitude_rad)};
  }
  Geodetic geodetic() const {
    return {std::atan2(sin_latitude, cos_latitude), std::atan2(sin_longitude, cos_longitude),
            height_m};
  }
};

/// Seed 1's spherical position: radius, longitude l and geocentric latitude δ.
struct SphericalPosition {
  double radius_m = 0.0;
  double longitude_rad = 0.0;
  double geocentric_latitude_rad = 0.0;
};

SphericalPosition to_spherical(const Vec3& r_pcpf_m);
Vec3 from_spherical(const SphericalPosition& s);

/// Geodetic ↔ PCPF for one planet. Holds GeographicLib's Geocentric object built once.
/// On a flat planet, PCPF is (east, north, up) from the point at latitude = longitude = 0, and the
/// horizontal position maps to latitude and longitude equirectangularly (north/R, east/R, R = a):
/// a display convention only, exact to invert.
class Geodesy {
 public:
  explicit Geodesy(const Planet& planet);

  /// Throws DomainError for non-finite input or |latitude| > π/2.
  Vec3 to_pcpf(const Geodetic& g) const;
  /// Throws DomainError for non-finite input.
  Geodetic to_geodetic(const Vec3& r_pcpf_m) const;
  /// Height above the reference surface only (what the atmosphere needs).
  double height(const Vec3& r_pcpf_m) const;
  /// Height (m) and local vertical (sines and cosines) at r (PCPF, m) for the right-hand side:
  /// Bowring's (1976) parametric-latitude iteration, trigonometry-free, in a homogeneous form:
  /// taken twice (5 square roots and 3 divisions, 3 square roots and 1 division of them on the
  /// dependency chain: ≈ 45 ns as a chain, against ≈ 150 ns for the general reverse), and once
  /// within the shell b (1 − 2e-3) < |r| < a (1 + 2e-3) (Earth: about −34 to +13 km at the
  /// equator, −13 to +34 km at the poles), where the second step moves the latitude by less than
  /// 1e-12 (≈ 32 ns as a chain). Agrees with GeographicLib to < 1e-8 m in height from −10 km to
  /// 10 000 km; in the sines to < 1e-15 outside the shell, < 1e-12 inside it on the Earth
  /// (6e-13 measured) and < 1e-11 on Mars (8e-12), 6 µm and 34 µm along the ground (tested);
  /// and with the normalised iteration to rounding. On the polar axis: latitude ±90°, longitude 0.
  LocalVertical local_vertical(const Vec3& r_pcpf_m) const;
  /// PCPF → NED at the geodetic position of r (on a flat planet: (north, east, down) axes).
  Mat3 C_ned_pcpf_at(const Vec3& r_pcpf_m) const;

  const Planet& planet() const { return planet_; }

  /// Within b (1 − kOneStepShell) < |r| < a (1 + kOneStepShell) local_vertical takes one Bowring
  /// step (see there).
  static constexpr double kOneStepShell = 2e-3;

 private:
  /// The Bowring iteration with (β, φ) normalised at every step, for the positions (|r| beyond
  /// 1e10 a, or within 1e-10 a of the centre) whose homogeneous form could leave the double range.
  /// r in PCPF (m), p = sqrt(x² + y²) > 0 (m); fills v's latitude and height (m).
  void local_vertical_normalised(const Vec3& r_pcpf_m, double p_m, LocalVertical& v) const;

  Planet planet_;
  GeographicLib::Geocentric geocentric_;
  // Constants of local_vertical, computed once (the ellipsoid's; unused on a flat planet).
  double a_ = 0.0, b_ = 0.0;     ///< equatorial and polar radii, m
  double e2_ = 0.0, ep2_ = 0.0;  ///< first and second eccentricity squared
  double one_minus_e2_ = 1.0;    ///< 1 − e² = (b/a)²
  double scale_ = 1.0;           ///< a power of two near 1/a, 1/m (scaling by it is exact)
  double inv_scale_ = 1.0;       ///< 1 / scale_, m (also a power of two)
  double a_scaled_ = 1.0, b_scaled_ = 1.0;            ///< a and b times scale_ (dimensionless)
  double a2_scaled_ = 1.0, b2_scaled_ = 1.0;          ///< their squares
  double ep2_b_ = 0.0, e2_a_b3_ = 0.0, e2_a4_ = 0.0;  ///< e'² B, e² A B³, e² A⁴ (scaled)
  double one_step_below_R2_ = 0.0;                    ///< (a (1 + kOneStepShell))², scaled
  double one_step_above_R2_ = 0.0;                    ///< (b (1 − kOneStepShell))², scaled
};

}  // namespace ascent
