// The flight engine against closed forms and against itself (issue: flight engine, "tests that must
// exist"). Each test states its reference and why its tolerance is what it is.
#include <gtest/gtest.h>

#include <cmath>

#include "ascent/simulation/simulation.hpp"
#include "ascent/verification/suite.hpp"

using namespace ascent;

namespace {

using verification::inert_stage;
using verification::liquid_engine;
using verification::vacuum_mission;

const EventRecord* find_event(const FlightResult& r, EventKind kind, int nth = 0) {
  for (const EventRecord& e : r.events)
    if (e.kind == kind && nth-- == 0) return &e;
  return nullptr;
}

}  // namespace

// Seed 2 §1.1: in uniform gravity without drag, a shot at speed v0 and elevation θ peaks at
// t = v0 sin θ / g, height (v0 sin θ)² / 2g, and lands at t = 2 v0 sin θ / g, range v0² sin 2θ / g.
// Tolerance 1e-9 relative (the issue's); the integrator runs at 1e-13 and the events are located to
// 1e-10 s, both far inside it.
TEST(FlightEngine, UniformGravityVacuumMatchesSeed2ClosedForms) {
  MissionSettings m = vacuum_mission(flat_earth(), GravitationKind::uniform);
  const double v0 = 150.0, theta = 50.0 * kDegToRad, g = kStandardGravity;
  FreeStart f;
  f.v_rel_ned_m_s = Vec3(0.0, v0 * std::cos(theta), -v0 * std::sin(theta));  // eastward
  m.free_start = f;
  m.vehicle.stages.push_back(inert_stage(10.0));
  const FlightResult r = simulate(m);
  ASSERT_TRUE(r.summary.apogee && r.summary.impact);
  const double t_apex = v0 * std::sin(theta) / g;
  EXPECT_NEAR(r.summary.apogee->time_s, t_apex, 1e-9 * t_apex);
  EXPECT_NEAR(r.summary.apogee->height_m, std::pow(v0 * std::sin(theta), 2) / (2 * g),
              1e-9 * 600.0);
  EXPECT_NEAR(r.summary.impact->time_s, 2 * t_apex, 1e-9 * 2 * t_apex);
  const double range = v0 * v0 * std::sin(2 * theta) / g;
  EXPECT_NEAR(r.summary.impact->downrange_m, range, 1e-9 * range);
  EXPECT_NEAR(r.summary.impact->r_pcpf_m.x(), range, 1e-9 * range);  // east
  EXPECT_NEAR(r.summary.impact_bearing_rad, 0.5 * kPi, 1e-12);
}

// Tsiolkovsky (Δv = g0 Isp ln(m0/mf) in vacuum without gravity, burnout time and mass) is checked
// by the verification suite (VerificationFamilies, tsiolkovsky_rows), not repeated here.

// A solid motor's delivered impulse equals its curve's integral (scaled by k_F k_t), and the mass
// at burnout equals the dry mass. With a vehicle of 1e9 kg, m Δv differs from the impulse by the
// propellant fraction (≈ 3e-9 × ½), so a 1e-9 relative comparison is against m̄ Δv with the mean
// mass.
TEST(FlightEngine, SolidMotorDeliversItsCurveImpulseAndBurnsToDryMass) {
  Planet p = spherical_earth(6371007.1809, 0.0);
  p.gm_m3_s2 = 0.0;
  for (double heavy : {0.0, 1e9}) {
    MissionSettings m = vacuum_mission(p, GravitationKind::inverse_square);
    FreeStart f;
    f.inertial = true;
    f.r_icp_m = Vec3(1e8, 0, 0);
    m.free_start = f;
    SolidMotorSettings solid;
    solid.thrust_curve_N =
        LinearTable({0.0, 0.2, 1.0, 2.5, 3.0}, {0.0, 2000.0, 1800.0, 1500.0, 0.0});
    solid.propellant_mass_kg = 3.0;
    solid.dry_mass_kg = 1.8;
    solid.thrust_scale = 1.05;
    solid.burn_time_scale = 0.9;
    StageSettings s = inert_stage(14.0 + heavy);
    s.units.push_back({"motor", solid});
    m.vehicle.stages.push_back(s);
    m.end.max_time_s = 5.0;
    const FlightResult r = simulate(m);
    const EventRecord* burnout = find_event(r, EventKind::burnout);
    ASSERT_NE(burnout, nullptr);
    const double impulse = 1.05 * 0.9 * solid.thrust_curve_N.integral();
    EXPECT_NEAR(burnout->state.time_s, 0.9 * 3.0, 1e-12);
    EXPECT_NEAR(burnout->state.mass_kg, 15.8 + heavy, 1e-9 * (15.8 + heavy));
    if (heavy > 0.0) {
      // Momentum balance: ∫T dt = ∫ m dv; with m nearly constant, I = m̄ Δv to O((Δm/m)²).
      const double m_mean = heavy + 14.0 + 1.8 + 1.5;
      EXPECT_NEAR(m_mean * burnout->state.v_icp_m_s.norm(), impulse, 1e-9 * impulse);
    } else {
      // Light vehicle: Δv = vₑ ln(m0/mf) with vₑ = I / m_p exactly (thrust-proportional burn).
      const double ve = impulse / 3.0;
      EXPECT_NEAR(burnout->state.v_icp_m_s.norm(), ve * std::log(18.8 / 15.8), 1e-10 * 300);
    }
  }
}

// On a rail, constant thrust T and mass m (ṁ ≈ 0 with a 1e12 s Isp), no drag, uniform gravity:
// v_exit = sqrt(2 (T/m − g sin θ) L). 1e-9 relative: the rail-exit event is located to 1e-10 s.
TEST(FlightEngine, RailExitSpeedMatchesConstantThrustClosedForm) {
  MissionSettings m = vacuum_mission(flat_earth(), GravitationKind::uniform);
  const double T = 2000.0, mass = 20.0, L = 5.2, theta = 85.0 * kDegToRad;
  m.launch = LaunchSite{{0, 0, 0}, L, theta, 0.3};
  StageSettings s = inert_stage(mass - 1.0);
  s.units.push_back(liquid_engine("engine", T, 1e12, 1.0, 0.0));
  m.vehicle.stages.push_back(s);
  m.end.max_time_s = 3.0;
  const FlightResult r = simulate(m);
  ASSERT_TRUE(r.summary.rail_exit);
  const double a = T / mass - kStandardGravity * std::sin(theta);
  EXPECT_NEAR(r.summary.rail_exit->speed_m_s, std::sqrt(2 * a * L), 1e-9 * 30);
  EXPECT_NEAR(r.summary.rail_exit->time_s, std::sqrt(2 * L / a), 1e-9);
  EXPECT_NEAR(r.summary.rail_exit->flight_path_angle_rad, theta, 1e-12);
  EXPECT_NEAR(r.summary.rail_exit->azimuth_rad, 0.3, 1e-12);
  const EventRecord* liftoff = find_event(r, EventKind::liftoff);
  ASSERT_NE(liftoff, nullptr);
  EXPECT_EQ(liftoff->state.time_s, 0.0);
}

// A vehicle whose thrust is below its weight stays on the pad, then lifts off when it exceeds it.
TEST(FlightEngine, StaysOnThePadUntilThrustExceedsWeight) {
  MissionSettings m = vacuum_mission(flat_earth(), GravitationKind::uniform);
  m.launch = LaunchSite{{0, 0, 0}, 2.0, 0.5 * kPi, 0.0};
  SolidMotorSettings solid;  // thrust ramps linearly from 0 to 400 N over 2 s; weight ≈ 98 N
  solid.thrust_curve_N = LinearTable({0.0, 2.0, 2.1}, {0.0, 400.0, 0.0});
  solid.propellant_mass_kg = 0.1;
  StageSettings s = inert_stage(9.9);
  s.units.push_back({"motor", solid});
  m.vehicle.stages.push_back(s);
  m.end.max_time_s = 3.0;
  const FlightResult r = simulate(m);
  const EventRecord* liftoff = find_event(r, EventKind::liftoff);
  ASSERT_NE(liftoff, nullptr);
  // T(t) = 200 t; lift-off when 200 t = m(t) g0, m(t) = 10 − 0.1 I(t)/I, I(t) = 100 t².
  const double mdot_coeff = 0.1 * 100.0 / 420.0;  // I_total = 400 + 20 = 420 N s
  // Solve 200 t = (10 − mdot_coeff t²) g0 by Newton.
  double t = 0.5;
  for (int i = 0; i < 50; ++i) {
    const double f = 200 * t - (10 - mdot_coeff * t * t) * kStandardGravity;
    t -= f / (200 + 2 * mdot_coeff * t * kStandardGravity);
  }
  EXPECT_NEAR(liftoff->state.time_s, t, 1e-9);
  EXPECT_NEAR(liftoff->state.height_m, 0.0, 1e-9);
}

// Staging bookkeeping: two strap-on boosters, a core and an upper stage, a fairing. All engines at
// constant full throttle, so each mass before and after each jettison is a hand computation.
TEST(FlightEngine, StagingMassBookkeepingMatchesHandComputation) {
  MissionSettings m = vacuum_mission(flat_earth(0.0), GravitationKind::uniform);
  FreeStart f;
  f.v_rel_ned_m_s = Vec3(0, 0, -100.0);
  m.free_start = f;
  m.end.stop_at_impact = false;
  StageSettings core = inert_stage(1000.0);
  core.name = "core";
  core.separation_delay_s = 1.0;
  auto booster = liquid_engine("booster", 100e3, 250.0, 2000.0, 300.0);
  booster.jettison_at_burnout = true;
  core.units.push_back(booster);
  booster.name = "booster2";
  core.units.push_back(booster);
  core.units.push_back(liquid_engine("core engine", 200e3, 300.0, 8000.0, 200.0));
  StageSettings upper = inert_stage(200.0);
  upper.name = "upper";
  upper.ignition_delay_s = 2.0;
  upper.units.push_back(liquid_engine("upper engine", 30e3, 340.0, 1500.0, 50.0));
  m.vehicle.stages = {core, upper};
  m.vehicle.payload_mass_kg = 500.0;
  m.vehicle.has_fairing = true;
  m.vehicle.fairing = {100.0, Trigger::at_time(60.0)};
  m.end.max_time_s = 400.0;
  const FlightResult r = simulate(m);

  const double g0 = kStandardGravity;
  const double mb = 100e3 / (g0 * 250), mc = 200e3 / (g0 * 300), mu = 30e3 / (g0 * 340);
  const double m0 = 2 * 2300 + 9200 + 1750 + 500 + 100;
  EXPECT_DOUBLE_EQ(m.vehicle.launch_mass(), m0);
  const double tb = 2000 / mb, tc = 8000 / mc;
  auto check = [&](EventKind kind, int nth, double t, double before, double after) {
    const EventRecord* e = find_event(r, kind, nth);
    ASSERT_NE(e, nullptr) << to_string(kind) << " " << nth;
    EXPECT_NEAR(e->state.time_s, t, 1e-9) << to_string(kind);
    EXPECT_NEAR(e->state.mass_kg + e->jettisoned_mass_kg, before, 1e-9 * before) << e->label;
    EXPECT_NEAR(e->state.mass_kg, after, 1e-9 * after) << e->label;
  };
  const double before_b = m0 - (2 * mb + mc) * tb;
  check(EventKind::booster_jettison, 0, tb, before_b, before_b - 300);
  check(EventKind::booster_jettison, 1, tb, before_b - 300, before_b - 600);
  const double before_f = m0 - 4000 - 600 - mc * 60.0;
  check(EventKind::fairing_jettison, 0, 60.0, before_f, before_f - 100);
  check(EventKind::stage_separation, 0, tc + 1.0, 3450.0, 2250.0);
  const EventRecord* ign = find_event(r, EventKind::ignition, 3);
  ASSERT_NE(ign, nullptr);
  EXPECT_EQ(ign->label, "upper engine");
  EXPECT_NEAR(ign->state.time_s, tc + 3.0, 1e-9);
  check(EventKind::burnout, 3, tc + 3.0 + 1500 / mu, 2250.0 - 1500.0, 2250.0 - 1500.0);
}

// Two-body motion (energy and angular momentum drift, the period between apogee events, the
// orbit in the summary) is checked by the verification suite's two-body family
// (VerificationFamilies.TwoBodyPeriodEnergyAndKeplerConic), not repeated here.

// A steering phase can start at an event: a vertical attitude hold on the rail, then a gravity turn
// (velocity-relative, ε = μ = 0) from rail exit.
TEST(FlightEngine, SteeringPhaseStartsAtAnEvent) {
  MissionSettings m = vacuum_mission(flat_earth(), GravitationKind::uniform);
  m.launch = LaunchSite{{0, 0, 0}, 3.0, 80.0 * kDegToRad, 0.0};
  StageSettings s = inert_stage(19.0);
  s.units.push_back(liquid_engine("engine", 2000.0, 1e12, 1.0, 0.0));
  m.vehicle.stages.push_back(s);
  SteeringPhase vertical;
  vertical.mode = SteeringMode::attitude;
  SteeringPhase turn;
  turn.start = Trigger::on(TriggerKind::rail_exit);
  m.steering.phases = {vertical, turn};
  m.end.max_time_s = 2.0;
  m.output.interval_s = 0.5;
  const FlightResult r = simulate(m);
  const EventRecord* exit = find_event(r, EventKind::rail_exit);
  const EventRecord* sw = find_event(r, EventKind::steering_switch);
  ASSERT_NE(exit, nullptr);
  ASSERT_NE(sw, nullptr);
  EXPECT_EQ(sw->state.time_s, exit->state.time_s);
  // After the switch thrust follows the velocity (80° at rail exit), so the path stays straight
  // only under gravity's bending: the flight-path angle falls below 80°, never rises to 90°.
  EXPECT_LT(r.trajectory.back().flight_path_angle_rad, 80.0 * kDegToRad);
}

// The three steppers fly Calisto to the same apogee and landing (dopri5 and dop853 at 1e-12 to 1
// mm; RK4 at a fixed 2 ms, whose global error ∝ h⁴ is below 1 cm here).
TEST(FlightEngine, StepperAgreementOnATypicalFlight) {
  MissionSettings m = vacuum_mission(earth_wgs84(), GravitationKind::zonal);
  m.atmosphere = Atmosphere(Us1976Atmosphere{});
  m.launch = LaunchSite{{0.5, -0.3, 100.0}, 4.0, 84.0 * kDegToRad, 1.0};
  SolidMotorSettings solid;
  solid.thrust_curve_N = LinearTable({0.0, 0.1, 2.0, 2.5}, {0.0, 1500.0, 1200.0, 0.0});
  solid.propellant_mass_kg = 1.5;
  solid.dry_mass_kg = 1.0;
  StageSettings s = inert_stage(8.0);
  s.units.push_back({"motor", solid});
  s.aerodynamics.reference_area_m2 = 0.008;
  s.aerodynamics.cd_power_off = LinearTable({0.0, 0.9, 1.1, 2.0}, {0.4, 0.45, 0.6, 0.5});
  m.vehicle.stages.push_back(s);
  std::vector<FlightResult> results;
  for (StepperKind k : {StepperKind::dopri5, StepperKind::dop853, StepperKind::rk4}) {
    m.integrator.stepper = k;
    m.integrator.relative_tolerance = m.integrator.absolute_tolerance = 1e-12;
    m.integrator.fixed_step_s = 0.002;
    results.push_back(simulate(m));
  }
  const double apogee = results[0].summary.apogee->height_m;
  EXPECT_NEAR(results[1].summary.apogee->height_m, apogee, 1e-3);
  EXPECT_NEAR(results[2].summary.apogee->height_m, apogee, 1e-2);
  EXPECT_NEAR(results[1].summary.rail_exit->speed_m_s, results[0].summary.rail_exit->speed_m_s,
              1e-6);
  for (int i = 1; i < 3; ++i)
    EXPECT_LT((results[i].summary.impact->r_pcpf_m - results[0].summary.impact->r_pcpf_m).norm(),
              i == 1 ? 1e-3 : 1e-2);
  // ROS34PW2 as the stepper of the whole flight, the rail included (where its W, the flight
  // model's own Jacobian, leaves the forces out): 3rd order, so at 1e-10. NOTE: the bounds are
  // what that tolerance lets one step make on the ICP coordinates, 1e-10 × 6.4e6 m = 6.4e-4 m
  // (the same as DOP853's above), and, for the rail-exit speed, 1e-10 of the 410 m/s ICP
  // velocity there (4e-8 m/s) for each step on the rail, with room for 25 of them; measured
  // 1.3e-6 m, 7.6e-8 m/s and 6.3e-7 m.
  m.integrator.stepper = m.integrator.parachute_stepper = StepperKind::ros34pw2;
  m.integrator.relative_tolerance = m.integrator.absolute_tolerance = 1e-10;
  const FlightResult ros = simulate(m);
  EXPECT_NEAR(ros.summary.apogee->height_m, apogee, 1e-3);
  EXPECT_NEAR(ros.summary.rail_exit->speed_m_s, results[0].summary.rail_exit->speed_m_s, 1e-6);
  EXPECT_LT((ros.summary.impact->r_pcpf_m - results[0].summary.impact->r_pcpf_m).norm(), 1e-3);
}

// A short event inside one step: in vacuum under uniform gravity the motion is a parabola, which
// Dormand–Prince integrates exactly, so a first step of 20 s is accepted whole. The fairing height
// (400 m, apex 509.9 m) is crossed upwards and back down inside that step, whose ends (0 m and
// 38.8 m) both lie below it; the step's sub-samples still catch the crossing, located exactly.
// The sub-samples come from either setting: a count per step, or a longest time between samples.
TEST(FlightEngine, ShortEventInsideOneStepIsFound) {
  auto fly = [](int subdivisions, double max_check_s) {
    MissionSettings m = vacuum_mission(flat_earth(), GravitationKind::uniform);
    m.integrator.relative_tolerance = m.integrator.absolute_tolerance = 1e-8;
    m.integrator.max_step_s = 100.0;
    m.integrator.initial_step_s = 20.0;
    m.integrator.event_subdivisions = subdivisions;
    m.integrator.event_max_check_s = max_check_s;
    FreeStart f;
    f.v_rel_ned_m_s = Vec3(0, 0, -100.0);
    m.free_start = f;
    m.vehicle.stages.push_back(inert_stage(10.0));
    m.vehicle.has_fairing = true;
    m.vehicle.fairing = {
        1.0, Trigger::when(TriggerKind::height_above_ellipsoid, 400.0, Crossing::up)};
    return simulate(m);
  };
  const double g = kStandardGravity, v0 = 100.0;
  const double t_expected = (v0 - std::sqrt(v0 * v0 - 2 * g * 400.0)) / g;
  for (const FlightResult& r : {fly(2, 1e9), fly(1, IntegratorSettings{}.event_max_check_s)}) {
    const EventRecord* fairing = find_event(r, EventKind::fairing_jettison);
    ASSERT_NE(fairing, nullptr);
    EXPECT_NEAR(fairing->state.time_s, t_expected, 1e-9);
    EXPECT_LT(r.statistics.steps, 6);  // a handful of steps for the whole 20.4 s flight
  }
  // NOTE: with the ends of each step alone (one sub-interval) the same flight misses it.
  EXPECT_EQ(find_event(fly(1, 1e9), EventKind::fairing_jettison), nullptr);
}
