// Parachute options (vehicle/vehicle.hpp): `replaces` (the opening canopy takes another's C_D S
// away, RocketPy's convention) and `body_drag = false` (the body's own aerodynamics stop under
// the canopy). Reference: the terminal speed v_t = sqrt(2 m g / (ρ C_D S)) of the drag area that
// acts, reached long before the ground. Tolerance 2e-3 relative: ρ grows by 1e-4 per metre of
// descent, and the speed lags its local terminal value by about v_t/g · dv_t/dt (a few 1e-4).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "../support/mission_text.hpp"
#include "ascent/environment/atmosphere.hpp"
#include "ascent/io/input_error.hpp"
#include "ascent/io/mission_file.hpp"
#include "ascent/simulation/simulation.hpp"

namespace {

using namespace ascent;

std::string drop(const std::string& main_options) {
  return R"(
[planet]
model = "flat_earth"
gravitation = "uniform"
[atmosphere]
model = "us76"
[start]
kind = "speed_azimuth_elevation"
latitude_deg = 0.0
longitude_deg = 0.0
height_m = 1500.0
speed_m_s = 0.0
azimuth_deg = 0.0
elevation_deg = -90.0
ground_height_m = 0.0
[vehicle]
[[vehicle.stages]]
structure_mass_kg = 20.0
[vehicle.stages.aerodynamics]
reference_area_m2 = 0.05
cd = 0.5
[[vehicle.parachutes]]
name = "drogue"
cd_area_m2 = 1.0
trigger = { time_s = 0.0 }
[[vehicle.parachutes]]
name = "main"
cd_area_m2 = 8.0
trigger = { time_s = 5.0 }
)" + main_options +
         R"(
[end]
max_time_s = 2000.0
[output]
interval_s = 0.0
)";
}

class ParachuteOptions : public test_support::MissionTextTest {
 protected:
  ParachuteOptions() : MissionTextTest("chutes") {}
  double landing_speed(const std::string& options) {
    const FlightResult r = fly(drop(options));
    EXPECT_TRUE(r.summary.impact.has_value());
    return r.summary.impact->speed_m_s;
  }
  static double terminal(double cd_area_m2) {
    const double rho = Us1976Atmosphere{}.at(0.0).density_kg_m3;
    return std::sqrt(2.0 * 20.0 * kStandardGravity / (rho * cd_area_m2));
  }
};

TEST_F(ParachuteOptions, ReplacesAndBodyDragSetTheDragAreaThatActs) {
  const double body = 0.5 * 0.05;
  const double both = landing_speed("");
  EXPECT_NEAR(both, terminal(1.0 + 8.0 + body), 2e-3 * both);
  const double replaced = landing_speed("replaces = \"drogue\"\n");
  EXPECT_NEAR(replaced, terminal(8.0 + body), 2e-3 * replaced);
  const double alone = landing_speed("replaces = \"drogue\"\nbody_drag = false\n");
  EXPECT_NEAR(alone, terminal(8.0), 2e-3 * alone);
  EXPECT_LT(both, replaced);
  EXPECT_LT(replaced, alone);
}

TEST_F(ParachuteOptions, ReplacingNoCanopyIsRefusedAtItsKey) {
  const std::string what = error_of(drop("replaces = \"drouge\"\n"));
  EXPECT_NE(what.find("bad.toml:"), std::string::npos) << what;
  EXPECT_NE(what.find("'replaces' names no other parachute: \"drouge\" (parachutes: "
                      "\"drogue\"; did you mean \"drogue\"?)"),
            std::string::npos)
      << what;
}

}  // namespace
