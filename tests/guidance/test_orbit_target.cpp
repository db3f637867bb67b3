// The cut-off target of an orbit goal (include/ascent/guidance/orbit_target.hpp): the state it
// describes lies on the orbit wanted, checked by Vallado's RV2COE (ascent/analytic/kepler.hpp).
#include <gtest/gtest.h>

#include <cmath>

#include "ascent/analytic/kepler.hpp"
#include "ascent/guidance/orbit_target.hpp"

using namespace ascent;

namespace {

constexpr double kMu = 3.986004418e14, kRe = 6378137.0;

OrbitGoal elliptical(std::optional<double> node, std::optional<double> cutoff_height) {
  OrbitGoal g;
  g.periapsis_height_m = 200e3;
  g.apoapsis_height_m = 1000e3;
  g.inclination_rad = 51.6 * kDegToRad;
  g.ascending_node_rad = node;
  g.cutoff_height_m = cutoff_height;
  return g;
}

}  // namespace

// A state with the target's radius, speed and flight-path angle in its plane (any point of the
// plane: here the node line) has the goal's apsides, inclination and node. Bounds: 1e-6 m (some
// 1e-13 relative: rounding in RV2COE) and 1e-12 rad.
TEST(OrbitTarget, CutoffStateIsOnTheOrbit) {
  for (const double h : {200e3, 250e3, 600e3, 1000e3}) {
    const CutoffTarget t = cutoff_target(elliptical(1.0, h), Vec3::UnitX(), Vec3::UnitY());
    EXPECT_NEAR(t.radius_m, kRe + h, 1e-9);
    const Vec3 ix(std::cos(1.0), std::sin(1.0), 0.0);
    const Vec3 iz = t.plane_normal_icp.cross(ix);
    const Vec3 r = t.radius_m * ix;
    const Vec3 v = t.speed_m_s * (std::sin(t.flight_path_angle_rad) * ix +
                                  std::cos(t.flight_path_angle_rad) * iz);
    const OrbitalElements el = elements_from_state(r, v, kMu);
    EXPECT_NEAR(el.periapsis_radius_m, kRe + 200e3, 1e-6) << h;
    EXPECT_NEAR(el.apoapsis_radius_m, kRe + 1000e3, 1e-6) << h;
    EXPECT_NEAR(el.inclination_rad, 51.6 * kDegToRad, 1e-12) << h;
    EXPECT_NEAR(el.raan_rad, 1.0, 1e-12) << h;
  }
}

// Without a node the plane goes through the vehicle (n · r = 0) and turns the way it moves
// (n · (r × v) > 0); at the latitude's own inclination the plane is the one heading due east.
TEST(OrbitTarget, FreeNodePlaneContainsTheVehicle) {
  const double lat = 28.5 * kDegToRad;
  const Vec3 r = (kRe + 100e3) * Vec3(std::cos(lat), 0.0, std::sin(lat));
  for (const Vec3& v : {Vec3(0.0, 1.0, 0.0), Vec3(0.0, 1.0, 1.0), Vec3(0.0, 1.0, -1.0)}) {
    const Vec3 n = cutoff_target(elliptical({}, {}), r, v).plane_normal_icp;
    EXPECT_NEAR(n.dot(r), 0.0, 1e-15 * r.norm());
    EXPECT_GT(n.dot(r.cross(v)), 0.0);
    EXPECT_NEAR(std::acos(n.z()), 51.6 * kDegToRad, 1e-14);
  }
  OrbitGoal due_east = elliptical({}, {});
  due_east.inclination_rad = lat;
  const Vec3 n = cutoff_target(due_east, r, Vec3::UnitY()).plane_normal_icp;
  EXPECT_NEAR(n.cross(r.normalized()).normalized().y(), 1.0, 1e-7);
}

TEST(OrbitTarget, FromElements) {
  const OrbitGoal g =
      OrbitGoal::from_elements(kRe + 600e3, 800e3 / (2.0 * kRe + 1200e3), 0.3, kRe, kMu);
  EXPECT_NEAR(g.periapsis_height_m, 200e3, 1e-6);
  EXPECT_NEAR(g.apoapsis_height_m, 1000e3, 1e-6);
  EXPECT_THROW(OrbitGoal::from_elements(kRe, 1.0, 0.3, kRe, kMu), DomainError);
}

TEST(OrbitTarget, RejectsGoalsThatAreNotOrbits) {
  const Vec3 r = (kRe + 100e3) * Vec3::UnitX(), v = Vec3::UnitY();
  OrbitGoal g = elliptical({}, {});
  g.apoapsis_height_m = 100e3;  // below periapsis
  EXPECT_THROW(cutoff_target(g, r, v), DomainError);
  g = elliptical({}, 1100e3);  // cut-off above apoapsis
  EXPECT_THROW(cutoff_target(g, r, v), DomainError);
  g = elliptical({}, {});
  g.periapsis_height_m = -10e3;
  EXPECT_THROW(cutoff_target(g, r, v), DomainError);
  g = elliptical({}, {});
  g.inclination_rad = 4.0;
  EXPECT_THROW(cutoff_target(g, r, v), DomainError);
}
