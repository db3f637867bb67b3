#include "ascent/environment/gravitation.hpp"

namespace ascent {

Gravitation::Gravitation(const Planet& planet, GravitationKind kind)
    : kind_(kind),
      flat_(planet.is_flat()),
      gm_(planet.gm_m3_s2),
      a_(planet.equatorial_radius_m),
      g0_(planet.is_flat()
              ? planet.surface_gravity_m_s2
              : planet.gm_m3_s2 / (planet.equatorial_radius_m * planet.equatorial_radius_m)),
      j2_(kind == GravitationKind::zonal ? planet.j2 : 0.0),
      j3_(kind == GravitationKind::zonal ? planet.j3 : 0.0),
      j4_(kind == GravitationKind::zonal ? planet.j4 : 0.0) {
  planet.validate();
  if (flat_ && kind == GravitationKind::zonal)
    throw DomainError("zonal gravitation needs a round planet, not a flat one");
}

Vec3 Gravitation::acceleration(const Vec3& r) const {
  require_finite(r, "gravitation: position");
  if (flat_) {
    if (kind_ == GravitationKind::uniform) return Vec3(0.0, 0.0, -g0_);
    const double ratio = a_ / (a_ + r.z());
    return Vec3(0.0, 0.0, -g0_ * ratio * ratio);
  }
  const double r2 = r.squaredNorm();
  if (!(r2 > 0.0)) throw DomainError("gravitation: position at the planet centre");
  const double rn = std::sqrt(r2);
  if (kind_ == GravitationKind::uniform) return (-g0_ / rn) * r;
  const double mu_r3 = gm_ / (r2 * rn);
  Vec3 g = -mu_r3 * r;
  if (kind_ == GravitationKind::inverse_square) return g;

  // NOTE: sin²δ = z²/r² and (a/r)² = a²/r² come from r² itself, so that the zonal factors below
  // are formed while the square root and the division for μ/r³ are still in flight.
  const double inv_r2 = 1.0 / r2;
  const double s2 = r.z() * r.z() * inv_r2;  // sin² of the geocentric latitude
  const double ar2 = a_ * a_ * inv_r2;
  // J2 (Vallado eq. 8-31; NESC Vol. II).
  double fxy = 1.0 - 1.5 * j2_ * ar2 * (5.0 * s2 - 1.0);
  double fz = 1.0 - 1.5 * j2_ * ar2 * (5.0 * s2 - 3.0);
  double gz_extra = 0.0;
  if (j3_ != 0.0) {
    // NOTE: the J3 z-term has a piece not proportional to z (the pear shape), kept apart.
    const double s = r.z() / rn, ar = a_ / rn;
    const double k = 2.5 * j3_ * ar2 * ar;
    fxy += k * (3.0 * s - 7.0 * s2 * s);
    fz += k * (6.0 * s - 7.0 * s2 * s);
    gz_extra += -mu_r3 * rn * k * (-0.6);
  }
  if (j4_ != 0.0) {
    const double k = 1.875 * j4_ * ar2 * ar2;
    fxy -= k * (1.0 - 14.0 * s2 + 21.0 * s2 * s2);
    fz -= k * (5.0 - (70.0 / 3.0) * s2 + 21.0 * s2 * s2);
  }
  g.x() *= fxy;
  g.y() *= fxy;
  g.z() = -mu_r3 * r.z() * fz + gz_extra;
  return g;
}

GravitationComponents Gravitation::components(const Vec3& r) const {
  require_finite(r, "gravitation: position");
  if (flat_) throw DomainError("gravitation components g_c, g_delta need a round planet");
  const double rn = r.norm();
  if (!(rn > 0.0)) throw DomainError("gravitation: position at the planet centre");
  return components_at(rn, r.z() / rn, std::hypot(r.x(), r.y()) / rn);
}

GravitationComponents Gravitation::components_at(double radius_m, double sin_latitude,
                                                 double cos_latitude) const {
  const double rn = radius_m, s = sin_latitude, c = cos_latitude;
  require_finite(rn, "gravitation: radius");
  if (flat_) throw DomainError("gravitation components g_c, g_delta need a round planet");
  if (!(rn > 0.0)) throw DomainError("gravitation: position at the planet centre");
  if (kind_ == GravitationKind::uniform) return {g0_, 0.0};
  const double ar = a_ / rn;
  // Legendre polynomials P_n(s) and their derivatives dP_n/ds.
  const double p2 = 0.5 * (3.0 * s * s - 1.0), dp2 = 3.0 * s;
  const double p3 = 0.5 * (5.0 * s * s * s - 3.0 * s), dp3 = 0.5 * (15.0 * s * s - 3.0);
  const double p4 = (35.0 * s * s * s * s - 30.0 * s * s + 3.0) / 8.0,
               dp4 = (140.0 * s * s * s - 60.0 * s) / 8.0;
  const double t2 = j2_ * ar * ar, t3 = j3_ * ar * ar * ar, t4 = j4_ * ar * ar * ar * ar;
  const double mu_r2 = gm_ / (rn * rn);
  return {mu_r2 * (1.0 - 3.0 * t2 * p2 - 4.0 * t3 * p3 - 5.0 * t4 * p4),
          -mu_r2 * (t2 * dp2 + t3 * dp3 + t4 * dp4) * c};
}

double Gravitation::potential(const Vec3& r) const {
  require_finite(r, "gravitation: position");
  if (flat_) {
    if (kind_ == GravitationKind::uniform) return -g0_ * r.z();
    return g0_ * a_ * a_ / (a_ + r.z()) - g0_ * a_;
  }
  const double rn = r.norm();
  if (!(rn > 0.0)) throw DomainError("gravitation: position at the planet centre");
  if (kind_ == GravitationKind::uniform) return -g0_ * rn;
  const double s = r.z() / rn, ar = a_ / rn;
  const double p2 = 0.5 * (3.0 * s * s - 1.0), p3 = 0.5 * (5.0 * s * s * s - 3.0 * s),
               p4 = (35.0 * s * s * s * s - 30.0 * s * s + 3.0) / 8.0;
  return gm_ / rn *
         (1.0 - j2_ * ar * ar * p2 - j3_ * ar * ar * ar * p3 - j4_ * ar * ar * ar * ar * p4);
}

Vec3 centrifugal_acceleration(const Planet& planet, const Vec3& r_pcpf) {
  const double w = planet.rotation_rate_rad_s;
  return Vec3(w * w * r_pcpf.x(), w * w * r_pcpf.y(), 0.0);
}

}  // namespace ascent
