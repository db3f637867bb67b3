// Gravitation models against their closed forms, GeographicLib's exact WGS-84 normal gravity and
// the NESC check-case data (NASA/TM-2015-218675).
#include <gtest/gtest.h>
#include <GeographicLib/NormalGravity.hpp>

#include "ascent/environment/frames.hpp"
#include "ascent/environment/gravitation.hpp"

using namespace ascent;

namespace {

// Central-difference gradient of the potential; step h gives an O(h²) truncation error.
Vec3 numerical_gradient(const Gravitation& g, const Vec3& r, double h) {
  Vec3 grad;
  for (int i = 0; i < 3; ++i) {
    Vec3 rp = r, rm = r;
    rp[i] += h;
    rm[i] -= h;
    grad[i] = (g.potential(rp) - g.potential(rm)) / (2 * h);
  }
  return grad;
}

}  // namespace

TEST(Gravitation, J2MatchesTheNescClosedForm) {
  const Planet earth = earth_wgs84();
  const Gravitation g(earth, GravitationKind::zonal);
  const double mu = earth.gm_m3_s2, a = earth.equatorial_radius_m, j2 = earth.j2;
  for (const Vec3& r : {Vec3(6.4e6, 1e5, 2e6), Vec3(-3e6, 4e6, -5e6), Vec3(0, 0, 6.36e6)}) {
    const double rn = r.norm(), zr2 = r.z() * r.z() / (rn * rn), k = 1.5 * j2 * a * a / (rn * rn);
    const Vec3 expected(-mu * r.x() / (rn * rn * rn) * (1 - k * (5 * zr2 - 1)),
                        -mu * r.y() / (rn * rn * rn) * (1 - k * (5 * zr2 - 1)),
                        -mu * r.z() / (rn * rn * rn) * (1 - k * (5 * zr2 - 3)));
    EXPECT_LT((g.acceleration(r) - expected).norm(), 1e-14 * expected.norm());
  }
}

TEST(Gravitation, AccelerationIsTheGradientOfThePotentialUpToJ4) {
  const Gravitation g(earth_wgs84_j4(), GravitationKind::zonal);
  for (const Vec3& r : {Vec3(6.4e6, 1e5, 2e6), Vec3(-3e6, 4e6, -5e6), Vec3(1e3, -2e3, 6.36e6),
                        Vec3(4.2e7, 0, 1e6)}) {
    // NOTE: h = 1 m: truncation ~ |∇³U| h² ≈ 1e-13 m/s², rounding ~ 1e-16 U / h ≈ 1e-8 m/s².
    const Vec3 num = numerical_gradient(g, r, 1.0);
    EXPECT_LT((g.acceleration(r) - num).norm(), 2e-8) << r.transpose();
  }
}

TEST(Gravitation, SeedComponentsAgreeWithTheCartesianVector) {
  const Planet earth = earth_wgs84_j4();
  const Gravitation g(earth, GravitationKind::zonal);
  for (const Vec3& r : {Vec3(6.4e6, 1e5, 2e6), Vec3(-3e6, 4e6, -5e6), Vec3(6.5e6, 0, 0)}) {
    const SphericalPosition s = to_spherical(r);
    const Mat3 C = C_lvlh_pcpf(s.geocentric_latitude_rad, s.longitude_rad);
    const Vec3 g_lvlh = C * g.acceleration(r);
    const GravitationComponents c = g.components(r);
    EXPECT_NEAR(-g_lvlh.x(), c.radial_inward_m_s2, 1e-14 * c.radial_inward_m_s2);
    EXPECT_NEAR(g_lvlh.y(), 0.0, 1e-14);
    EXPECT_NEAR(g_lvlh.z(), c.north_m_s2, 1e-13);
  }
  // Seed 1's J2-only expressions, and g_δ pointing towards the Equator in each hemisphere.
  const Planet e2 = earth_wgs84();
  const Gravitation gj2(e2, GravitationKind::zonal);
  const double mu = e2.gm_m3_s2, a = e2.equatorial_radius_m, J2 = e2.j2;
  const double r = 6.6e6, d = 0.7;
  const GravitationComponents c = gj2.components(from_spherical({r, 0.2, d}));
  const double sd = std::sin(d), cd = std::cos(d);
  EXPECT_NEAR(c.radial_inward_m_s2,
              mu / (r * r) * (1 - 1.5 * J2 * (a / r) * (a / r) * (3 * sd * sd - 1)), 1e-14);
  EXPECT_NEAR(c.north_m_s2, -3 * mu * J2 * a * a * sd * cd / (r * r * r * r), 1e-16);
  EXPECT_LT(c.north_m_s2, 0.0);
  EXPECT_GT(gj2.components(from_spherical({r, 0.2, -d})).north_m_s2, 0.0);
}

TEST(Gravitation, NescLocalGravityAt30000FtOverZeroZero) {
  // NESC Atmos_01 t = 0: localGravity_ft_s2 = 32.1065364063 (SIM 05); the issue quotes
  // 32.1065359519 ft/s² = 9.7860722 m/s² (SIM 04). Their spread (1.4e-7 m/s²) is the tolerance.
  const Planet earth = earth_wgs84();
  const Geodesy geo(earth);
  const Gravitation g(earth, GravitationKind::zonal);
  const Vec3 r = geo.to_pcpf({0.0, 0.0, 30000 * 0.3048});
  const Vec3 down = C_ned_pcpf(0.0, 0.0).row(2).transpose();
  const double g_down = g.acceleration(r).dot(down);
  EXPECT_NEAR(g_down, 32.1065359519 * 0.3048, 2e-7);
  EXPECT_NEAR(g_down / 0.3048, 32.1065364063, 5e-7);
}

TEST(Gravitation, GravityMatchesGeographicLibNormalGravityWithinTheOmittedJ4) {
  // NormalGravity is the exact field of the WGS-84 level ellipsoid (gravitation + centrifugal). Our
  // J2 model omits the ellipsoid's J4 = −2.37e-6 (and J6 …), whose term is at most 5 μ/r² |J4|
  // (a/r)⁴ |P4| · (n+1 = 5 radially) ≈ 1.2e-4 m/s² at the surface. Tolerance: that bound.
  const Planet earth = earth_wgs84();
  const GeographicLib::NormalGravity normal(earth.equatorial_radius_m, earth.gm_m3_s2,
                                            earth.rotation_rate_rad_s, earth.flattening, true);
  EXPECT_NEAR(normal.DynamicalFormFactor(2), earth.j2, 1e-11);
  const double j4 = normal.DynamicalFormFactor(4);
  const Geodesy geo(earth);
  const Gravitation g(earth, GravitationKind::zonal);
  for (double lat : {-90.0, -60.0, -30.0, 0.0, 15.0, 45.0, 89.0, 90.0}) {
    for (double h : {0.0, 10e3, 100e3, 1000e3}) {
      const Vec3 r = geo.to_pcpf({lat * kDegToRad, 0.3, h});
      const Vec3 ours = g.acceleration(r) + centrifugal_acceleration(earth, r);
      double gx, gy, gz;
      normal.U(r.x(), r.y(), r.z(), gx, gy, gz);
      const double rn = r.norm(), ar = earth.equatorial_radius_m / rn;
      const double bound = 5.0 * earth.gm_m3_s2 / (rn * rn) * std::abs(j4) * std::pow(ar, 4) * 1.5;
      EXPECT_LT((ours - Vec3(gx, gy, gz)).norm(), bound) << lat << " " << h;
      // and the difference is real: it is not below a tenth of the J4 scale at the surface
      if (h == 0.0 && lat == 0.0) {
        EXPECT_GT((ours - Vec3(gx, gy, gz)).norm(), 0.1 * bound / 1.5);
      }
    }
  }
}

TEST(Gravitation, UniformAndInverseSquare) {
  const Gravitation flat(flat_earth(), GravitationKind::uniform);
  EXPECT_EQ(flat.acceleration(Vec3(1e3, -2e3, 5e4)), Vec3(0, 0, -kStandardGravity));
  const Planet fe = flat_earth();
  const Gravitation flat_r2(fe, GravitationKind::inverse_square);
  const double R = fe.equatorial_radius_m;
  EXPECT_NEAR(flat_r2.acceleration(Vec3(0, 0, 1e5)).z(),
              -kStandardGravity * R * R / ((R + 1e5) * (R + 1e5)), 1e-14);
  const Planet sphere = spherical_earth();
  const Gravitation pm(sphere, GravitationKind::inverse_square);
  const Vec3 r(3e6, 4e6, 5e6);
  EXPECT_LT((pm.acceleration(r) + sphere.gm_m3_s2 / std::pow(r.norm(), 3) * r).norm(), 1e-15);
  const Gravitation uni(sphere, GravitationKind::uniform);
  EXPECT_NEAR(uni.acceleration(r).norm(), sphere.gm_m3_s2 / (R * R), 1e-14);
  EXPECT_THROW(Gravitation(fe, GravitationKind::zonal), DomainError);
}

TEST(Gravitation, CentrifugalIsSeparateAndPerpendicularToTheAxis) {
  const Planet earth = earth_wgs84();
  const Vec3 r(6378137.0, 0, 0);
  const Vec3 c = centrifugal_acceleration(earth, r);
  EXPECT_NEAR(c.x(), earth.rotation_rate_rad_s * earth.rotation_rate_rad_s * r.x(), 1e-18);
  EXPECT_EQ(centrifugal_acceleration(earth, Vec3(0, 0, 6.3e6)), Vec3::Zero());
}

TEST(Gravitation, RejectsNonFiniteAndCentre) {
  const Gravitation g(earth_wgs84(), GravitationKind::zonal);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(g.acceleration(Vec3(nan, 0, 0)), DomainError);
  EXPECT_THROW(g.acceleration(Vec3(INFINITY, 0, 0)), DomainError);
  EXPECT_THROW(g.acceleration(Vec3::Zero()), DomainError);
  Planet bad = earth_wgs84();
  bad.flattening = 1.5;
  EXPECT_THROW(bad.validate(), DomainError);
}

TEST(Planet, PresetsCarryThePublishedConstants) {
  const Planet e = earth_wgs84();
  EXPECT_EQ(e.equatorial_radius_m, 6378137.0);
  EXPECT_EQ(e.flattening, 1.0 / 298.257223563);
  EXPECT_EQ(e.gm_m3_s2, 3.986004418e14);
  EXPECT_EQ(e.rotation_rate_rad_s, 7.292115e-5);
  EXPECT_EQ(e.j2, 0.00108262982);
  EXPECT_EQ(spherical_earth().equatorial_radius_m, 6371007.1809);
  EXPECT_EQ(flat_earth().surface_gravity_m_s2, 9.80665);
  EXPECT_NO_THROW(moon().validate());
  EXPECT_NO_THROW(mars().validate());
  EXPECT_NEAR(mars().surface_gravity_m_s2, 3.71, 0.01);
  EXPECT_NEAR(moon().surface_gravity_m_s2, 1.62, 0.01);
}

TEST(Gravitation, ComponentsFromRadiusAndLatitudeMatchComponentsFromPosition) {
  const Gravitation g(earth_wgs84_j4(), GravitationKind::zonal);
  for (double d : {-1.2, -0.4, 0.0, 0.3, 1.1}) {
    for (double r : {6.37e6, 7.0e6, 4.2e7}) {
      const GravitationComponents a = g.components(from_spherical({r, 0.7, d}));
      const GravitationComponents b = g.components_at(r, std::sin(d), std::cos(d));
      EXPECT_NEAR(b.radial_inward_m_s2, a.radial_inward_m_s2, 1e-15 * a.radial_inward_m_s2);
      EXPECT_NEAR(b.north_m_s2, a.north_m_s2, 1e-13 * std::abs(a.north_m_s2) + 1e-18);
    }
  }
  EXPECT_THROW(g.components_at(0.0, 0.0, 1.0), DomainError);
  EXPECT_THROW(g.components_at(NAN, 0.0, 1.0), DomainError);
  EXPECT_THROW(Gravitation(flat_earth(), GravitationKind::uniform).components_at(1.0, 0.0, 1.0),
               DomainError);
}
