// Geodetic <-> PCPF conversions (GeographicLib, Karney 2011) and geocentric latitude.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "ascent/environment/frames.hpp"

using namespace ascent;

TEST(Geodesy, RoundTripsBelowOneMillimetreEverywhere) {
  const Geodesy geo(earth_wgs84());
  for (double lat : {-90.0, -89.999999, -45.0, -0.0, 0.0, 30.0, 89.9999, 90.0}) {
    for (double lon : {-180.0, -179.999999, -90.0, 0.0, 45.0, 179.999999, 180.0}) {
      for (double h : {-100.0, 0.0, 1400.0, 30e3, 400e3, 1000e3}) {
        const Geodetic g{lat * kDegToRad, lon * kDegToRad, h};
        const Vec3 r = geo.to_pcpf(g);
        const Vec3 back = geo.to_pcpf(geo.to_geodetic(r));
        EXPECT_LT((back - r).norm(), 1e-3) << lat << " " << lon << " " << h;
        const Geodetic g2 = geo.to_geodetic(r);
        EXPECT_NEAR(g2.height_m, h, 1e-6);
        EXPECT_NEAR(g2.latitude_rad, g.latitude_rad, 1e-12);
      }
    }
  }
}

TEST(Geodesy, KnownPoints) {
  const Planet e = earth_wgs84();
  const Geodesy geo(e);
  // Equator, prime meridian, NESC case 1: X = 6387281.0 m at 30 000 ft.
  EXPECT_NEAR(geo.to_pcpf({0, 0, 9144.0}).x(), 6387281.0, 1e-6);
  // North pole: z = b + h.
  const Vec3 pole = geo.to_pcpf({kPi / 2, 0.0, 1000.0});
  EXPECT_NEAR(pole.z(), e.polar_radius_m() + 1000.0, 1e-6);
  EXPECT_NEAR(std::hypot(pole.x(), pole.y()), 0.0, 1e-6);
  // ±180° longitude name the same meridian.
  EXPECT_LT((geo.to_pcpf({0.3, kPi, 0}) - geo.to_pcpf({0.3, -kPi, 0})).norm(), 1e-6);
}

TEST(Geodesy, GeocentricLatitudeIsNotGeodeticLatitude) {
  const Planet e = earth_wgs84();
  const Geodesy geo(e);
  const double phi = 45.0 * kDegToRad;
  const Vec3 r = geo.to_pcpf({phi, 0.0, 0.0});
  const double delta = to_spherical(r).geocentric_latitude_rad;
  // On the surface: tan δ = (1 − e²) tan φ.
  EXPECT_NEAR(std::tan(delta), (1 - e.eccentricity_squared()) * std::tan(phi), 1e-14);
  EXPECT_GT(phi - delta, 0.19 * kDegToRad);  // ≈ 0.192° at 45°
}

TEST(Geodesy, SphericalRoundTrip) {
  const SphericalPosition s{7e6, -2.5, 1.1};
  const SphericalPosition back = to_spherical(from_spherical(s));
  EXPECT_NEAR(back.radius_m, s.radius_m, 1e-8);
  EXPECT_NEAR(back.longitude_rad, s.longitude_rad, 1e-15);
  EXPECT_NEAR(back.geocentric_latitude_rad, s.geocentric_latitude_rad, 1e-15);
}

TEST(Geodesy, SphereAndFlatPlanets) {
  const Planet sphere = spherical_earth();
  const Geodesy s(sphere);
  const Vec3 r = s.to_pcpf({0.4, 1.0, 5000.0});
  EXPECT_NEAR(r.norm(), sphere.equatorial_radius_m + 5000.0, 1e-8);
  EXPECT_NEAR(s.height(r), 5000.0, 1e-8);
  const Geodesy flat(flat_earth());
  const Vec3 p(1000.0, -2000.0, 300.0);
  EXPECT_EQ(flat.height(p), 300.0);
  EXPECT_LT((flat.to_pcpf(flat.to_geodetic(p)) - p).norm(), 1e-9);
  const Vec3 down = flat.C_ned_pcpf_at(p).row(2).transpose();
  EXPECT_EQ(down, Vec3(0, 0, -1));
}

TEST(Geodesy, RejectsNonFiniteInput) {
  const Geodesy geo(earth_wgs84());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(geo.to_pcpf({nan, 0, 0}), DomainError);
  EXPECT_THROW(geo.to_pcpf({0, INFINITY, 0}), DomainError);
  EXPECT_THROW(geo.to_pcpf({2.0, 0, 0}), DomainError);
  EXPECT_THROW(geo.to_geodetic(Vec3(nan, 1, 1)), DomainError);
  EXPECT_THROW(geo.height(Vec3(1, INFINITY, 1)), DomainError);
}

namespace {

// Whether local_vertical takes one Bowring step at r (Geodesy::kOneStepShell).
bool in_one_step_shell(const Planet& planet, const Vec3& r) {
  return planet.flattening > 0.0 &&
         r.norm() > planet.polar_radius_m() * (1.0 - Geodesy::kOneStepShell) &&
         r.norm() < planet.equatorial_radius_m * (1.0 + Geodesy::kOneStepShell);
}

// The bound on the sines of the latitude within that shell (frames.hpp): one step's error grows
// with the flattening (6e-13 measured on the Earth, 8e-12 on Mars).
double one_step_sines_bound(const Planet& planet) { return planet.name == "mars" ? 1e-11 : 1e-12; }

}  // namespace

TEST(Geodesy, FastLocalVerticalAgreesWithGeographicLib) {
  for (const Planet& planet : {earth_wgs84(), mars(), spherical_earth()}) {
    const Geodesy geo(planet);
    double worst_h = 0.0, worst_s = 0.0, worst_s_shell = 0.0;
    for (double lat = -90.0; lat <= 90.0; lat += 7.5) {
      for (double lon : {-180.0, -33.0, 0.0, 101.0}) {
        for (double h : {-10e3, 0.0, 1400.0, 35e3, 400e3, 1000e3, 10000e3}) {
          const Geodetic g{lat * kDegToRad, lon * kDegToRad, h};
          const Vec3 r = geo.to_pcpf(g);
          const LocalVertical v = geo.local_vertical(r);
          worst_h = std::max(worst_h, std::abs(v.height_m - h));
          double& worst = in_one_step_shell(planet, r) ? worst_s_shell : worst_s;
          worst = std::max({worst, std::abs(v.sin_latitude - std::sin(g.latitude_rad)),
                            std::abs(v.cos_latitude - std::cos(g.latitude_rad))});
          if (std::abs(lat) < 90.0) {
            EXPECT_NEAR(v.sin_longitude, std::sin(g.longitude_rad), 1e-15);
            EXPECT_NEAR(v.cos_longitude, std::cos(g.longitude_rad), 1e-15);
          }
        }
      }
    }
    // NOTE: the bound is rounding of GeographicLib's own forward (≈ 1e-9 m at 10 000 km).
    EXPECT_LT(worst_h, 1e-8) << planet.name;
    EXPECT_LT(worst_s, 1e-15) << planet.name;
    EXPECT_LT(worst_s_shell, one_step_sines_bound(planet)) << planet.name;
  }
  const Geodesy geo(earth_wgs84());
  const LocalVertical pole = geo.local_vertical(Vec3(0, 0, -6356752.314245 - 100.0));
  EXPECT_NEAR(pole.height_m, 100.0, 1e-6);
  EXPECT_EQ(pole.sin_latitude, -1.0);
}

// Across the edges of the shell where one Bowring step is taken (frames.hpp), on both sides of
// each: the height is continuous to rounding and the sines jump by less than the shell's bound.
TEST(Geodesy, FastLocalVerticalIsSeamlessAtTheOneStepShellEdges) {
  for (const Planet& planet : {earth_wgs84(), mars()}) {
    const Geodesy geo(planet);
    for (double lat = -90.0; lat <= 90.0; lat += 2.5) {
      const Vec3 dir = geo.to_pcpf({lat * kDegToRad, 0.7, 0.0}).normalized();
      for (double edge : {planet.polar_radius_m() * (1.0 - Geodesy::kOneStepShell),
                          planet.equatorial_radius_m * (1.0 + Geodesy::kOneStepShell)}) {
        const Vec3 below = edge * (1.0 - 1e-13) * dir, above = edge * (1.0 + 1e-13) * dir;
        ASSERT_NE(in_one_step_shell(planet, below), in_one_step_shell(planet, above));
        const LocalVertical a = geo.local_vertical(below), b = geo.local_vertical(above);
        const Geodetic ref = geo.to_geodetic(below);
        EXPECT_NEAR(a.height_m, ref.height_m, 1e-8) << planet.name << " " << lat;
        EXPECT_NEAR(b.height_m - a.height_m, (above - below).norm(), 1e-8);
        EXPECT_NEAR(a.sin_latitude, b.sin_latitude, one_step_sines_bound(planet));
        EXPECT_NEAR(a.cos_latitude, b.cos_latitude, one_step_sines_bound(planet));
      }
    }
  }
}

TEST(Geodesy, FastLocalVerticalDenseSweepAndFarAndNearPoints) {
  // A denser sweep than above (every 1.5° of latitude, heights to the Moon's distance) against
  // GeographicLib's exact reverse; the homogeneous form must keep Bowring's accuracy everywhere.
  for (const Planet& planet : {earth_wgs84(), mars()}) {
    const Geodesy geo(planet);
    double worst_h = 0.0, worst_s = 0.0, worst_s_shell = 0.0;
    for (double lat = -89.25; lat <= 89.25; lat += 1.5) {
      for (double lon : {-179.9, -90.0, 12.5, 77.7}) {
        for (double h : {-20e3, -1.0, 0.0, 0.5, 100.0, 5e3, 12e3, 86e3, 2e6, 36e6, 384e6}) {
          const Geodetic g{lat * kDegToRad, lon * kDegToRad, h};
          const Vec3 r = geo.to_pcpf(g);
          const LocalVertical v = geo.local_vertical(r);
          const Geodetic ref = geo.to_geodetic(r);
          // NOTE: 1e-8 m near the surface, plus a few ulp of |r| far out (both are rounding).
          const double dh = std::abs(v.height_m - ref.height_m);
          EXPECT_LE(dh, 1e-8 + 1e-15 * std::abs(ref.height_m))
              << planet.name << " " << lat << " " << lon << " " << h;
          if (std::abs(h) < 1e7) worst_h = std::max(worst_h, dh);
          double& worst = in_one_step_shell(planet, r) ? worst_s_shell : worst_s;
          worst = std::max({worst, std::abs(v.sin_latitude - std::sin(ref.latitude_rad)),
                            std::abs(v.cos_latitude - std::cos(ref.latitude_rad))});
          EXPECT_NEAR(v.sin_latitude * v.sin_latitude + v.cos_latitude * v.cos_latitude, 1.0,
                      1e-15);
        }
      }
    }
    EXPECT_LT(worst_h, 1e-8) << planet.name;
    EXPECT_LT(worst_s, 1e-15) << planet.name;
    EXPECT_LT(worst_s_shell, one_step_sines_bound(planet)) << planet.name;
  }
  // Beyond |r| = 1e10 and within 1e-10 of the centre, in units of 2^22 m (WGS-84's scale), the
  // normalised iteration takes over: the two forms agree across the switch, never NaN.
  const Geodesy geo(earth_wgs84());
  for (const Vec3& d : {Vec3(0.6, 0.0, 0.8), Vec3(-0.3, 0.4, -0.866), Vec3(1.0, 1e-3, 1e-9)}) {
    const Vec3 dir = d.normalized();
    for (double radius : {1e10 * 4194304.0, 1e-10 * 4194304.0}) {
      const LocalVertical in = geo.local_vertical(radius * (1.0 - 1e-6) * dir);
      const LocalVertical out = geo.local_vertical(radius * (1.0 + 1e-6) * dir);
      EXPECT_TRUE(std::isfinite(in.height_m) && std::isfinite(out.height_m)) << radius;
      EXPECT_NEAR(in.sin_latitude, out.sin_latitude, 1e-9) << radius;
      EXPECT_NEAR(in.cos_latitude, out.cos_latitude, 1e-9) << radius;
      EXPECT_NEAR(out.sin_latitude * out.sin_latitude + out.cos_latitude * out.cos_latitude, 1.0,
                  1e-15);
      if (radius > 1.0) {
        const Geodetic ref = geo.to_geodetic(radius * (1.0 + 1e-6) * dir);
        EXPECT_NEAR(out.height_m / ref.height_m, 1.0, 1e-15);
        EXPECT_NEAR(out.sin_latitude, std::sin(ref.latitude_rad), 1e-15);
        EXPECT_NEAR(in.sin_latitude, out.sin_latitude, 1e-15);
      }
    }
  }
}
