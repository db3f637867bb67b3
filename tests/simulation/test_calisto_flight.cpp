// Calisto from lift-off to impact through the library API.
#include <gtest/gtest.h>

#include <utility>
#include <vector>

#include "../support/missions.hpp"
#include "ascent/simulation/simulation.hpp"

using namespace ascent;

// The flight's structure through the library API: the events in their order, the time history
// on its exact grid, the mass, and the landing on the launch site's ground.
//  - Events: the sequence of the mission (docs/outputs.md), times non-decreasing.
//  - Samples at t = k·0.1 s exactly (the dense output's grid), up to the impact.
//  - Mass: non-increasing and, from burnout on, the dry mass reached there, both to the dense
//    output's rounding: a few ulps of 16 kg (3.6e-15 kg, one ulp, measured; bound 1e-13 kg). That
//    mass is the structure (14.426 kg) and the motor's case (1.815 kg): the mass flow follows the
//    piecewise-linear thrust, whose nodes the steps land on, and DOPRI5 integrates a linear
//    function exactly, so what is left is the rounding of 32 steps (3.6e-15 kg measured; bound
//    1e-12 kg).
//  - Impact: the height crossing located to 1e-10 s at 5.2 m/s on the dense output, and the
//    impact state is that output: its height above launch is within 5e-10 m of zero, plus the
//    geodetic conversion's rounding, an ulp of the 6.4e6 m coordinates (9e-10 m): bound 2e-9 m
//    (1.1e-10 m measured).
TEST(CalistoFlight, EventsSamplesMassAndLandingAreConsistent) {
  const MissionSettings m = test_missions::calisto();
  const FlightResult r = simulate(m);
  const std::vector<EventKind> expected = {EventKind::start,
                                           EventKind::ignition,
                                           EventKind::liftoff,
                                           EventKind::rail_exit,
                                           EventKind::max_dynamic_pressure,
                                           EventKind::burnout,
                                           EventKind::apogee,
                                           EventKind::parachute_trigger,
                                           EventKind::parachute_deployed,
                                           EventKind::parachute_trigger,
                                           EventKind::parachute_deployed,
                                           EventKind::impact};
  ASSERT_EQ(r.events.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(r.events[i].kind, expected[i]) << i << ": " << to_string(r.events[i].kind);
    if (i > 0) {
      EXPECT_GE(r.events[i].state.time_s, r.events[i - 1].state.time_s) << i;
    }
  }
  EXPECT_EQ(r.summary.termination, "impact");
  const Sample& impact = r.events.back().state;

  ASSERT_GT(r.trajectory.size(), 3000u);
  const double burnout_s = r.summary.burnouts.at(0).state.time_s;
  const double dry_kg = r.summary.burnouts.at(0).state.mass_kg;
  EXPECT_NEAR(dry_kg, 14.426 + 1.815, 1e-12);
  for (std::size_t k = 0; k < r.trajectory.size(); ++k) {
    const Sample& s = r.trajectory[k];
    ASSERT_EQ(s.time_s, static_cast<double>(k) * m.output.interval_s) << k;
    ASSERT_LE(s.time_s, impact.time_s) << k;
    if (k > 0) {
      ASSERT_LE(s.mass_kg, r.trajectory[k - 1].mass_kg + 1e-13) << k;
    }
    if (s.time_s > burnout_s) {
      ASSERT_NEAR(s.mass_kg, dry_kg, 1e-13) << k;
    }
  }
  EXPECT_NEAR(impact.height_above_launch_m, 0.0, 2e-9);
  EXPECT_LT(impact.height_rate_m_s, 0.0);
}

namespace {

// Both flights reach the same apogee bit for bit, and a lands within 10 cm of the reference. NOTE:
// the reference (all-DOPRI5 at 1e-11) is itself within 4e-6 m of the 1e-13 one; what the bound
// holds to is the default parachute tolerance's own error, 3.8 cm measured (docs/performance.md),
// with a factor of about 2.5 for other step sequences, ten times inside the study's 1 m criterion.
void expect_same_ascent_and_landing_near(const FlightResult& a, const FlightResult& b,
                                         const FlightResult& reference) {
  ASSERT_TRUE(a.summary.impact && b.summary.impact && reference.summary.impact);
  EXPECT_EQ(a.summary.apogee->time_s, b.summary.apogee->time_s);
  EXPECT_EQ(a.summary.apogee->height_m, b.summary.apogee->height_m);
  EXPECT_LT((a.summary.impact->r_pcpf_m - reference.summary.impact->r_pcpf_m).norm(), 0.1);
}

}  // namespace

// Under a parachute the flight switches to ROS34PW2 once the descent has settled (the settled
// descent is stiff: DOPRI5's step is held near 3.3 V_t/(2g) by stability). Against an all-DOPRI5
// flight at 1e-11, the default flight lands within 10 cm, 10 cm / 5.2 m/s in time (3.8 cm and
// 1.2 ms measured; see expect_same_ascent_and_landing_near). Far fewer evaluations (563 against
// 2036), and the ascent is the same flight bit for bit.
TEST(CalistoFlight, StiffDescentStepperAgreesWithTheExplicitOne) {
  const MissionSettings m = test_missions::calisto();
  MissionSettings explicit_only = m;
  explicit_only.integrator.parachute_stepper = explicit_only.integrator.stepper;
  MissionSettings reference = explicit_only;
  test_missions::set_tolerances_everywhere(reference.integrator, 1e-11);
  const FlightResult r = simulate(m), e = simulate(explicit_only), ref = simulate(reference);
  expect_same_ascent_and_landing_near(r, e, ref);
  ASSERT_TRUE(r.summary.impact && ref.summary.impact);
  EXPECT_NEAR(r.summary.impact->time_s, ref.summary.impact->time_s, 0.1 / 5.2);
  // The settled terminal speed. NOTE: a regression bound, not one derived from the tolerance:
  // L-stable steps annihilate earlier errors, so what remains is the last step's local error,
  // which the parachute tolerance lets be as large as 0.4 m/s (1e-3 of ICP velocity components
  // near 400 m/s); measured 6.9e-5 m/s (4.9e-5 at 1e-4), bound at about fifteen times that.
  EXPECT_NEAR(r.summary.impact->speed_m_s, ref.summary.impact->speed_m_s, 1e-3);
  EXPECT_LT(r.statistics.rhs_evaluations, 0.7 * e.statistics.rhs_evaluations);
}

// The parachute tolerances (default 1e-3) take over at the first opening, after apogee here: the
// ascent is the same flight bit for bit as with 1e-7 throughout, the impact point stays within
// 10 cm of the 1e-11 reference (3.8 cm measured against 0.6 mm; docs/performance.md) and the
// flight needs fewer evaluations (563 against 1024 measured).
TEST(CalistoFlight, ParachuteTolerancesGovernOnlyTheDescent) {
  const MissionSettings m = test_missions::calisto();
  MissionSettings tight = m;
  tight.integrator.parachute_relative_tolerance = m.integrator.relative_tolerance;
  tight.integrator.parachute_absolute_tolerance = m.integrator.absolute_tolerance;
  MissionSettings reference = m;
  test_missions::set_tolerances_everywhere(reference.integrator, 1e-11);
  const FlightResult r = simulate(m), t = simulate(tight), ref = simulate(reference);
  expect_same_ascent_and_landing_near(r, t, ref);
  expect_same_ascent_and_landing_near(t, r, ref);
  EXPECT_LT(r.statistics.rhs_evaluations, 0.85 * t.statistics.rhs_evaluations);
}

// OutputSettings::record_events = false keeps only the events the summary is built from; the
// flight and its summary are the same to the bit (the maxima see every event's point through the
// forces there, recorded or not).
TEST(CalistoFlight, SummaryOnlyEventsLeaveTheFlightAndItsSummaryAsTheyAre) {
  MissionSettings m = test_missions::calisto();
  m.output.interval_s = 0.0;
  const FlightResult full = simulate(m);
  m.output.record_events = false;
  const FlightResult brief = simulate(m);

  std::vector<EventKind> kept;
  for (const EventRecord& e : full.events)
    if (e.kind == EventKind::rail_exit || e.kind == EventKind::burnout ||
        e.kind == EventKind::apogee || e.kind == EventKind::impact)
      kept.push_back(e.kind);
  ASSERT_EQ(kept.size(), 4u);
  ASSERT_EQ(brief.events.size(), kept.size());
  for (std::size_t i = 0; i < kept.size(); ++i) EXPECT_EQ(brief.events[i].kind, kept[i]);
  EXPECT_LT(brief.events.size(), full.events.size());

  EXPECT_EQ(brief.statistics.steps, full.statistics.steps);
  EXPECT_EQ(brief.statistics.rhs_evaluations, full.statistics.rhs_evaluations);
  const Summary &a = full.summary, &b = brief.summary;
  ASSERT_TRUE(b.apogee && b.impact && b.rail_exit);
  for (const auto& [x, y] : {std::pair{*a.apogee, *b.apogee}, std::pair{*a.impact, *b.impact},
                             std::pair{*a.rail_exit, *b.rail_exit}}) {
    EXPECT_EQ(x.time_s, y.time_s);
    EXPECT_EQ(x.r_icp_m, y.r_icp_m);
    EXPECT_EQ(x.height_m, y.height_m);
    EXPECT_EQ(x.downrange_m, y.downrange_m);
    EXPECT_EQ(x.speed_m_s, y.speed_m_s);
  }
  ASSERT_EQ(b.burnouts.size(), a.burnouts.size());
  EXPECT_EQ(b.burnouts[0].state.time_s, a.burnouts[0].state.time_s);
  EXPECT_EQ(b.max_mach.value, a.max_mach.value);
  EXPECT_EQ(b.max_mach.time_s, a.max_mach.time_s);
  EXPECT_EQ(b.max_dynamic_pressure_Pa.value, a.max_dynamic_pressure_Pa.value);
  EXPECT_EQ(b.max_dynamic_pressure_Pa.time_s, a.max_dynamic_pressure_Pa.time_s);
  EXPECT_EQ(b.max_acceleration_g.value, a.max_acceleration_g.value);
  EXPECT_EQ(b.max_speed_m_s.value, a.max_speed_m_s.value);
  EXPECT_EQ(b.max_speed_m_s.time_s, a.max_speed_m_s.time_s);
  EXPECT_EQ(b.final_time_s, a.final_time_s);
}
