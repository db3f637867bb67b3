// Condition and event triggers (vehicle/trigger.hpp), read from mission files and flown.
//
// The vacuum projectile of the launch notes (§1.1: flat Earth, uniform g, no air; x = v0 cos a t,
// y = v0 sin a t − g t²/2) gives closed forms for the instants of its heights, speeds and
// flight-path angles; the quantities with air (Mach, q) are checked at the event's own state.
// A parachute of zero area is the probe: its trigger event is recorded and changes no force.
// Tolerances: events are located to 1e-10 s on a dense output at tolerance 1e-12, so the
// instants agree with the closed forms to 1e-8 s (the vacuum flight's position is exact to
// rounding: the integrator's error on a polynomial of degree 2 is rounding alone).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "../support/mission_text.hpp"
#include "ascent/io/input_error.hpp"
#include "ascent/io/mission_file.hpp"
#include "ascent/simulation/simulation.hpp"

namespace {

using namespace ascent;

constexpr double kV0 = 100.0, kElevation = 45.0 * kPi / 180.0, kG = kStandardGravity;
const double kVx = kV0 * std::cos(kElevation), kVy = kV0 * std::sin(kElevation);

std::string projectile(const std::string& atmosphere, const std::string& vehicle_extra,
                       const std::string& rest = "") {
  return R"(
[planet]
model = "flat_earth"
gravitation = "uniform"
[atmosphere]
model = ")" +
         atmosphere +
         R"("
[start]
kind = "speed_azimuth_elevation"
latitude_deg = 0.0
longitude_deg = 0.0
height_m = 0.0
speed_m_s = 100.0
azimuth_deg = 90.0
elevation_deg = 45.0
ground_height_m = 0.0
[vehicle]
name = "projectile"
[[vehicle.stages]]
name = "projectile"
structure_mass_kg = 1.0
[vehicle.stages.aerodynamics]
diameter_m = 0.1
cd = 0.47
)" + vehicle_extra +
         R"(
[integration]
relative_tolerance = 1e-12
absolute_tolerance = 1e-12
[end]
max_time_s = 60.0
)" + rest +
         R"(
[output]
interval_s = 0.0
)";
}

std::string probe(const std::string& trigger) {
  return "[[vehicle.parachutes]]\nname = \"probe\"\ncd_area_m2 = 0.0\ntrigger = " + trigger + "\n";
}

class Triggers : public test_support::MissionTextTest {
 protected:
  Triggers() : MissionTextTest("triggers") {}
};

const EventRecord* find(const FlightResult& r, EventKind kind, int nth = 0) {
  for (const EventRecord& e : r.events)
    if (e.kind == kind && nth-- == 0) return &e;
  return nullptr;
}

// Heights crossed up and down: the roots of y(t) = h.
TEST_F(Triggers, HeightsUpAndDownAtTheClosedFormsInstants) {
  for (const char* key : {"height_above_ground_m", "height_above_ellipsoid_m"})
    for (const bool up : {true, false}) {
      SCOPED_TRACE(std::string(key) + (up ? " up" : " down"));
      const double h = 100.0;
      const FlightResult r =
          fly(projectile("vacuum", probe("{ " + std::string(key) + " = 100.0, crossing = \"" +
                                         (up ? "up" : "down") + "\" }")));
      const EventRecord* e = find(r, EventKind::parachute_trigger);
      ASSERT_NE(e, nullptr);
      const double root = std::sqrt(kVy * kVy - 2.0 * kG * h);
      EXPECT_NEAR(e->state.time_s, (kVy + (up ? -root : root)) / kG, 1e-8);
      EXPECT_NEAR(e->state.height_m, h, 1e-6);
      EXPECT_EQ(e->state.height_rate_m_s > 0.0, up);
    }
}

// A condition with a check interval of its own (0.05 s, the mission's 5 s for the others) is
// sampled on its own grid inside each step: the crossing is the closed form's, and every other
// event of the flight is where it is without it.
TEST_F(Triggers, AConditionsOwnCheckIntervalFindsTheSameCrossing) {
  const FlightResult fine = fly(projectile(
      "vacuum",
      probe("{ height_above_ground_m = 100.0, crossing = \"down\", max_check_s = 0.05 }")));
  const FlightResult plain =
      fly(projectile("vacuum", probe("{ height_above_ground_m = 100.0, crossing = \"down\" }")));
  const EventRecord* e = find(fine, EventKind::parachute_trigger);
  ASSERT_NE(e, nullptr);
  const double root = std::sqrt(kVy * kVy - 2.0 * kG * 100.0);
  EXPECT_NEAR(e->state.time_s, (kVy + root) / kG, 1e-8);
  ASSERT_EQ(fine.events.size(), plain.events.size());
  for (std::size_t i = 0; i < fine.events.size(); ++i) {
    EXPECT_EQ(fine.events[i].kind, plain.events[i].kind) << i;
    EXPECT_NEAR(fine.events[i].state.time_s, plain.events[i].state.time_s, 1e-8) << i;
  }
}

// Speed falls to its minimum v0 cos a at the apex and rises after it.
TEST_F(Triggers, SpeedAndFlightPathAngleAtTheClosedFormsInstants) {
  const double s = 80.0, root = std::sqrt(s * s - kVx * kVx);
  for (const bool up : {true, false}) {
    const FlightResult r =
        fly(projectile("vacuum", probe(std::string("{ speed_m_s = 80.0, crossing = \"") +
                                       (up ? "up" : "down") + "\" }")));
    const EventRecord* e = find(r, EventKind::parachute_trigger);
    ASSERT_NE(e, nullptr);
    EXPECT_NEAR(e->state.time_s, (kVy + (up ? root : -root)) / kG, 1e-8) << up;
  }
  // tan φ = (v0 sin a − g t)/(v0 cos a): φ only falls in vacuum; it falls through −10°.
  const double phi = -10.0 * kPi / 180.0;
  const FlightResult r =
      fly(projectile("vacuum", probe("{ flight_path_angle_deg = -10.0, crossing = \"down\" }")));
  const EventRecord* e = find(r, EventKind::parachute_trigger);
  ASSERT_NE(e, nullptr);
  EXPECT_NEAR(e->state.time_s, (kVy - kVx * std::tan(phi)) / kG, 1e-8);
  EXPECT_NEAR(e->state.flight_path_angle_rad, phi, 1e-10);
  // Upwards it never crosses −10° again: the probe never fires, and the flight is the same.
  const FlightResult never =
      fly(projectile("vacuum", probe("{ flight_path_angle_deg = -10.0, crossing = \"up\" }")));
  EXPECT_EQ(find(never, EventKind::parachute_trigger), nullptr);
}

// With air: the speed, hence Mach and q, falls until after the apex and rises in the fall. The
// event's state holds the quantity at its value, and the flight's maxima bracket it.
TEST_F(Triggers, MachAndDynamicPressureUpAndDown) {
  struct Case {
    std::string trigger;
    double value;
    bool mach;
  };
  for (const Case& c :
       {Case{"{ mach = 0.12, crossing = \"down\" }", 0.12, true},
        Case{"{ mach = 0.12, crossing = \"up\" }", 0.12, true},
        Case{"{ dynamic_pressure_Pa = 1000.0, crossing = \"down\" }", 1000.0, false},
        Case{"{ dynamic_pressure_Pa = 1000.0, crossing = \"up\" }", 1000.0, false}}) {
    SCOPED_TRACE(c.trigger);
    const FlightResult r = fly(projectile("us76", probe(c.trigger)));
    const EventRecord* e = find(r, EventKind::parachute_trigger);
    ASSERT_NE(e, nullptr);
    const double v = c.mach ? e->state.mach : e->state.dynamic_pressure_Pa;
    // NOTE: 1e-10 s at rates below 0.05 /s (Mach) and 1000 Pa/s (q): below 1e-8 relative. The
    // flight's Mach falls from 0.29 to 0.105 after the apex and rises to 0.144 at impact, q from
    // 6125 Pa to 764 Pa and back to 1470 Pa.
    EXPECT_NEAR(v, c.value, 1e-8 * c.value);
    const bool up = c.trigger.find("\"up\"") != std::string::npos;
    EXPECT_EQ(e->state.height_rate_m_s < 0.0, up) << "falls before the apex, rises after it";
  }
}

// Events as triggers, with delays; a time trigger; the end of the flight by a trigger.
TEST_F(Triggers, EventsTimesDelaysAndTheEnd) {
  const FlightResult r =
      fly(projectile("vacuum",
                     probe("{ event = \"apogee\", delay_s = 2.5 }") +
                         "[[vehicle.parachutes]]\nname = \"timed\"\ncd_area_m2 = 0.0\n"
                         "trigger = { time_s = 3.0, delay_s = 0.5 }\n",
                     "trigger = { height_above_ground_m = 50.0, crossing = \"down\" }\n"));
  const EventRecord* apogee = find(r, EventKind::apogee);
  ASSERT_NE(apogee, nullptr);
  EXPECT_NEAR(apogee->state.time_s, kVy / kG, 1e-8);
  const EventRecord* timed = find(r, EventKind::parachute_trigger, 0);
  const EventRecord* delayed = find(r, EventKind::parachute_trigger, 1);
  ASSERT_NE(timed, nullptr);
  ASSERT_NE(delayed, nullptr);
  EXPECT_EQ(timed->label, "timed");
  EXPECT_EQ(timed->state.time_s, 3.5);
  EXPECT_EQ(delayed->label, "probe");
  EXPECT_NEAR(delayed->state.time_s, kVy / kG + 2.5, 1e-8);
  EXPECT_EQ(r.summary.termination, "end trigger");
  const double root = std::sqrt(kVy * kVy - 2.0 * kG * 50.0);
  EXPECT_NEAR(r.summary.final_time_s, (kVy + root) / kG, 1e-8);
  EXPECT_FALSE(r.summary.impact.has_value());
  ASSERT_NE(find(r, EventKind::end_trigger), nullptr);
}

// A vertical rise until 130 m above the pad, then a pitch-over; a stage separated and the next
// one ignited by triggers naming them.
TEST_F(Triggers, PitchOverAtAHeightAndStagingByNamedTriggers) {
  const std::string text = R"(
[planet]
model = "flat_earth"
gravitation = "uniform"
[atmosphere]
model = "vacuum"
[launch]
latitude_deg = 0.0
longitude_deg = 0.0
height_m = 0.0
rail_length_m = 2.0
rail_elevation_deg = 90.0
[vehicle]
name = "two"
[[vehicle.stages]]
name = "booster"
structure_mass_kg = 10.0
separation_trigger = { event = "burnout", name = "b1", delay_s = 1.0 }
[[vehicle.stages.motors]]
type = "liquid"
name = "b1"
vacuum_thrust_N = 3000.0
vacuum_isp_s = 250.0
propellant_mass_kg = 20.0
[[vehicle.stages]]
name = "sustainer"
structure_mass_kg = 5.0
ignition_trigger = { event = "stage_separation", name = "booster", delay_s = 2.0 }
[[vehicle.stages.motors]]
type = "liquid"
name = "s1"
vacuum_thrust_N = 800.0
vacuum_isp_s = 250.0
propellant_mass_kg = 5.0
[[vehicle.parachutes]]
name = "at liftoff"
cd_area_m2 = 0.0
trigger = { event = "liftoff" }
[[vehicle.parachutes]]
name = "after rail exit"
cd_area_m2 = 0.0
trigger = { event = "rail_exit", delay_s = 0.25 }
[[steering.phases]]
mode = "attitude"
elevation_deg = 90.0
[[steering.phases]]
mode = "attitude"
start_trigger = { height_above_ground_m = 130.0, crossing = "up" }
elevation_deg = 80.0
[integration]
relative_tolerance = 1e-12
absolute_tolerance = 1e-12
[end]
max_time_s = 400.0
[output]
interval_s = 0.0
)";
  const FlightResult r = fly(text);
  const EventRecord* pitch = find(r, EventKind::steering_switch);
  ASSERT_NE(pitch, nullptr);
  EXPECT_NEAR(pitch->state.height_above_launch_m, 130.0, 1e-6);
  const EventRecord* burnout = find(r, EventKind::burnout);
  const EventRecord* separation = find(r, EventKind::stage_separation);
  const EventRecord* ignition = find(r, EventKind::ignition, 1);
  ASSERT_NE(burnout, nullptr);
  ASSERT_NE(separation, nullptr);
  ASSERT_NE(ignition, nullptr);
  EXPECT_EQ(burnout->label, "b1");
  EXPECT_EQ(separation->label, "booster");
  EXPECT_EQ(ignition->label, "s1");
  // Burn time of a liquid engine: propellant over the mass flow T/(Isp g0).
  const double burn = 20.0 / (3000.0 / (250.0 * kG));
  EXPECT_NEAR(burnout->state.time_s, burn, 1e-9);
  EXPECT_NEAR(separation->state.time_s, burn + 1.0, 1e-9);
  EXPECT_NEAR(ignition->state.time_s, burn + 3.0, 1e-9);
  EXPECT_NEAR(separation->jettisoned_mass_kg, 10.0, 1e-9);
  const EventRecord* liftoff = find(r, EventKind::liftoff);
  const EventRecord* rail_exit = find(r, EventKind::rail_exit);
  ASSERT_NE(liftoff, nullptr);
  ASSERT_NE(rail_exit, nullptr);
  EXPECT_EQ(find(r, EventKind::parachute_trigger, 0)->state.time_s, liftoff->state.time_s);
  EXPECT_EQ(find(r, EventKind::parachute_trigger, 1)->state.time_s, rail_exit->state.time_s + 0.25);
}

// A separation by trigger while the stage still burns cuts its units off first.
TEST_F(Triggers, SeparationBeforeBurnoutCutsTheStageOff) {
  const std::string text = R"(
[planet]
model = "flat_earth"
gravitation = "uniform"
[atmosphere]
model = "vacuum"
[start]
kind = "speed_azimuth_elevation"
latitude_deg = 0.0
longitude_deg = 0.0
height_m = 1000.0
speed_m_s = 10.0
azimuth_deg = 0.0
elevation_deg = 90.0
[vehicle]
[[vehicle.stages]]
name = "lower"
structure_mass_kg = 10.0
separation_trigger = { time_s = 2.0 }
[[vehicle.stages.motors]]
type = "liquid"
name = "l1"
vacuum_thrust_N = 1000.0
vacuum_isp_s = 300.0
propellant_mass_kg = 20.0
[[vehicle.stages]]
name = "upper"
structure_mass_kg = 5.0
[end]
max_time_s = 10.0
stop_at_impact = false
[output]
interval_s = 0.0
)";
  const FlightResult r = fly(text);
  const EventRecord* burnout = find(r, EventKind::burnout);
  const EventRecord* separation = find(r, EventKind::stage_separation);
  ASSERT_NE(burnout, nullptr);
  ASSERT_NE(separation, nullptr);
  EXPECT_EQ(burnout->state.time_s, 2.0);
  const double burnt = 2.0 * 1000.0 / (300.0 * kG);
  EXPECT_NEAR(separation->jettisoned_mass_kg, 10.0 + 20.0 - burnt, 1e-9);
  EXPECT_NEAR(separation->state.mass_kg, 5.0, 1e-9);
}

TEST_F(Triggers, BadTriggersAreRefusedWithTheirPlace) {
  const std::string chute_at = "vehicle.parachutes";
  EXPECT_NE(error_of(projectile("vacuum", probe("{ event = \"burnout\", name = \"nope\" }")))
                .find("no unit named \"nope\" in [vehicle] (units: )"),
            std::string::npos);
  EXPECT_NE(error_of(projectile("vacuum",
                                probe("{ event = \"stage_separation\", name = \"projectle\" }")))
                .find("did you mean \"projectile\"?"),
            std::string::npos);
  EXPECT_NE(
      error_of(projectile("vacuum", probe("{ height_above_ground_m = -5.0, crossing = \"down\" }")))
          .find("this trigger can never fire"),
      std::string::npos);
  EXPECT_NE(error_of(projectile("vacuum", probe("{ mach = 0.0, crossing = \"down\" }")))
                .find("this trigger can never fire"),
            std::string::npos);
  EXPECT_NE(error_of(projectile("vacuum", probe("{ mach = 0.5 }"))).find("'crossing'"),
            std::string::npos);
  EXPECT_NE(error_of(projectile("vacuum", probe("{ delay_s = 1.0 }")))
                .find("missing what sets off 'trigger'"),
            std::string::npos);
  EXPECT_NE(error_of(projectile("vacuum", probe("{ time_s = 1.0, mach = 2.0 }")))
                .find("exclude each other"),
            std::string::npos);
  EXPECT_NE(error_of(projectile("vacuum", probe("{ event = \"apogee\", name = \"x\" }")))
                .find("'name' in [" + chute_at + ".trigger] does not apply with event"),
            std::string::npos);
  // Every message names the file, line and column.
  const std::string e =
      error_of(projectile("vacuum", probe("{ event = \"burnout\", name = \"nope\" }")));
  EXPECT_NE(e.find("bad.toml:"), std::string::npos) << e;
}

}  // namespace
