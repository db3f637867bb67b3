#include "ascent/environment/frames.hpp"

#include <cmath>

namespace ascent {

Mat3 C_ned_pcpf(double lat, double lon) {
  const double sp = std::sin(lat), cp = std::cos(lat), sl = std::sin(lon), cl = std::cos(lon);
  Mat3 m;
  m << -sp * cl, -sp * sl, cp,  //
      -sl, cl, 0.0,             //
      -cp * cl, -cp * sl, -sp;
  return m;
}

Mat3 C_enu_pcpf(double lat, double lon) {
  const double sp = std::sin(lat), cp = std::cos(lat), sl = std::sin(lon), cl = std::cos(lon);
  Mat3 m;
  m << -sl, cl, 0.0,           //
      -sp * cl, -sp * sl, cp,  //
      cp * cl, cp * sl, sp;
  return m;
}

SphericalPosition to_spherical(const Vec3& r) {
  require_finite(r, "position");
  const double rho = std::hypot(r.x(), r.y());
  return {r.norm(), std::atan2(r.y(), r.x()), std::atan2(r.z(), rho)};
}

Vec3 from_spherical(const SphericalPosition& s) {
  const double cd = std::cos(s.geocentric_latitude_rad);
  return s.radius_m * Vec3(cd * std::cos(s.longitude_rad), cd * std::sin(s.longitude_rad),
                           std::sin(s.geocentric_latitude_rad));
}

Geodesy::Geodesy(const Planet& planet)
    : planet_(planet),
      // NOTE: GeographicLib rejects a non-positive radius; a flat planet still carries one.
      geocentric_(planet.equatorial_radius_m, planet.is_flat() ? 0.0 : planet.flattening) {
  planet_.validate();
  a_ = planet_.equatorial_radius_m;
  b_ = planet_.polar_radius_m();
  e2_ = planet_.eccentricity_squared();
  one_minus_e2_ = 1.0 - e2_;
  ep2_ = e2_ / one_minus_e2_;
  // NOTE: a power of two, so that scaling lengths by it (and back) is exact: a·scale is in [1, 2).
  scale_ = std::ldexp(1.0, -std::ilogb(a_));
  inv_scale_ = 1.0 / scale_;
  a_scaled_ = a_ * scale_;
  b_scaled_ = b_ * scale_;
  a2_scaled_ = a_scaled_ * a_scaled_;
  b2_scaled_ = b_scaled_ * b_scaled_;
  ep2_b_ = ep2_ * b_scaled_;
  e2_a_b3_ = e2_ * a_scaled_ * b2_scaled_ * b_scaled_;
  e2_a4_ = e2_ * a2_scaled_ * a2_scaled_;
  one_step_below_R2_ = a2_scaled_ * (1.0 + kOneStepShell) * (1.0 + kOneStepShell);
  one_step_above_R2_ = b2_scaled_ * (1.0 - kOneStepShell) * (1.0 - kOneStepShell);
}

Vec3 Geodesy::to_pcpf(const Geodetic& g) const {
  require_finite(g.latitude_rad, "latitude");
  require_finite(g.longitude_rad, "longitude");
  require_finite(g.height_m, "height");
  if (std::abs(g.latitude_rad) > 0.5 * kPi * (1.0 + 1e-15))
    throw DomainError("latitude must be within [-90, 90] deg");
  if (planet_.is_flat()) {
    const double R = planet_.equatorial_radius_m;
    return Vec3(R * g.longitude_rad, R * g.latitude_rad, g.height_m);
  }
  double x, y, z;
  geocentric_.Forward(g.latitude_rad * kRadToDeg, g.longitude_rad * kRadToDeg, g.height_m, x, y, z);
  return Vec3(x, y, z);
}

Geodetic Geodesy::to_geodetic(const Vec3& r) const {
  require_finite(r, "position");
  if (planet_.is_flat()) {
    const double R = planet_.equatorial_radius_m;
    return {r.y() / R, r.x() / R, r.z()};
  }
  double lat, lon, h;
  geocentric_.Reverse(r.x(), r.y(), r.z(), lat, lon, h);
  return {lat * kDegToRad, lon * kDegToRad, h};
}

double Geodesy::height(const Vec3& r) const { return local_vertical(r).height_m; }

LocalVertical Geodesy::local_vertical(const Vec3& r) const {
  require_finite(r, "position");
  // NOTE: one named result on every path, so that it is built in place in the caller's (the
  // return value optimisation); a copy out of a temporary made here showed as store-to-load
  // forwarding stalls (the fields are written one by one and read back in pairs).
  LocalVertical v;
  if (planet_.is_flat()) {
    v = LocalVertical::of(to_geodetic(r));
    return v;
  }
  // NOTE: sqrt(x² + y²) rather than std::hypot, several times slower; no overflow is possible here.
  const double p = std::sqrt(r.x() * r.x() + r.y() * r.y());
  if (p > 0.0) {
    v.sin_longitude = r.y() / p;
    v.cos_longitude = r.x() / p;
  }
  if (planet_.flattening == 0.0) {
    const double rn = r.norm();
    v.height_m = rn - a_;
    if (rn > 0.0) {
      v.sin_latitude = r.z() / rn;
      v.cos_latitude = p / rn;
    }
    return v;
  }
  if (p == 0.0) {
    v.sin_latitude = r.z() >= 0.0 ? 1.0 : -1.0;
    v.cos_latitude = 0.0;
    v.height_m = std::abs(r.z()) - b_;
    return v;
  }
  // Lengths in units of about a (exact scaling): P, Z and the radii A, B are near 1 at the surface.
  const double X = r.x() * scale_, Y = r.y() * scale_, Z = r.z() * scale_;
  const double P2 = X * X + Y * Y;
  const double R2 = P2 + Z * Z;
  // NOTE: the homogeneous quantities below grow as (|r|/a)^26; within 1e-10 a < |r| < 1e10 a they
  // stay far inside the double range (1e±260). Beyond, the normalised iteration is used.
  if (!(R2 > 1e-20 && R2 < 1e20)) {
    local_vertical_normalised(r, p, v);
    return v;
  }
  // Bowring: tan φ = (z + e'² b sin³β) / (p − e² a cos³β), tan β = (b/a) tan φ, β first from the
  // point itself (tan β = a z / (b p)). NOTE: (c, s) ∝ (cos β, sin β) is never normalised: both
  // sides of tan φ are multiplied by |(c, s)|³ instead, which leaves one square root and no
  // division per step on the dependency chain (the normalised form needs two of each). And since
  // c and the denominator are p times a factor at every step, only p² enters until the end, so the
  // square root of p runs beside the iteration rather than before it.
  const double A = a_scaled_;
  // Step 1, from (c, s) = (B P, A Z): den = P D.
  double s = A * Z;
  double n2 = b2_scaled_ * P2 + s * s;
  double n3 = n2 * std::sqrt(n2);
  double num = Z * n3 + ep2_b_ * (s * s * s);
  double D = n3 - e2_a_b3_ * P2;
  // Step 2, from (c, s) = (A den, B num) = (A P D, B num).
  // NOTE: the first step's start is exact on the ellipsoid, and its error grows with the height
  // squared: near the surface the second step changes the latitude by less than 1e-12 on the
  // Earth (1e-11 on Mars) and the height not at all (the height's error is second order in the
  // latitude's). Skipping it there takes a square root off the chain, 43 → 31 ns of the call's
  // latency; Calisto's whole flight stays inside the shell.
  if (!(R2 > one_step_above_R2_ && R2 < one_step_below_R2_)) {
    s = b_scaled_ * num;
    n2 = a2_scaled_ * P2 * (D * D) + s * s;
    n3 = n2 * std::sqrt(n2);
    num = Z * n3 + ep2_b_ * (s * s * s);
    D = n3 - e2_a4_ * P2 * (D * D * D);
  }
  // (cos φ, sin φ) ∝ (P D, num).
  const double den2 = P2 * (D * D), num2 = num * num;
  const double inv_n = 1.0 / std::sqrt(den2 + num2);
  const double P = p * scale_;
  v.sin_latitude = num * inv_n;
  v.cos_latitude = P * D * inv_n;
  // h = p cos φ + z sin φ − a sqrt(1 − e² sin²φ), with 1 − e² sin²φ = (den² + (1 − e²) num²) / n²:
  // NOTE: written over the common 1/n so that its square root runs beside the normalisation's.
  const double w = std::sqrt(den2 + one_minus_e2_ * num2);
  v.height_m = (P2 * D + Z * num - A * w) * inv_n * inv_scale_;
  return v;
}

void Geodesy::local_vertical_normalised(const Vec3& r, double p, LocalVertical& v) const {
  const double a = a_, b = b_, e2 = e2_, ep2 = ep2_;
  // Parametric latitude β, first from the point itself, then from the latitude it gives.
  double cb = b * p, sb = a * r.z();
  double n = std::sqrt(cb * cb + sb * sb);
  cb /= n;
  sb /= n;
  double cphi = 0.0, sphi = 0.0;
  for (int i = 0; i < 2; ++i) {
    const double num = r.z() + ep2 * b * sb * sb * sb;
    const double den = p - e2 * a * cb * cb * cb;
    n = std::sqrt(den * den + num * num);
    cphi = den / n;
    sphi = num / n;
    cb = a * cphi;
    sb = b * sphi;
    n = std::sqrt(cb * cb + sb * sb);
    cb /= n;
    sb /= n;
  }
  v.sin_latitude = sphi;
  v.cos_latitude = cphi;
  v.height_m = p * cphi + r.z() * sphi - a * std::sqrt(1.0 - e2 * sphi * sphi);
}

Mat3 Geodesy::C_ned_pcpf_at(const Vec3& r) const {
  if (planet_.is_flat()) {
    Mat3 m;
    m << 0.0, 1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, -1.0;
    return m;
  }
  const Geodetic g = to_geodetic(r);
  return C_ned_pcpf(g.latitude_rad, g.longitude_rad);
}

}  // namespace ascent
