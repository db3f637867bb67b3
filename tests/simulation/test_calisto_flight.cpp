// Calisto from lift-off to impact through the library API.
#include <gtest/gtest.h>

#include <cstdio>

#include "../support/missions.hpp"
#include "ascent/simulation/simulation.hpp"

using namespace ascent;

TEST(CalistoFlight, FliesToApogeeAndLands) {
  MissionSettings m = test_missions::calisto();
  const FlightResult r = simulate(m);
  for (const auto& e : r.events)
    std::printf("%-22s %-8s t=%10.5f h=%10.3f v=%9.3f m=%8.4f mach=%6.4f\n", to_string(e.kind),
                e.label.c_str(), e.state.time_s, e.state.height_above_launch_m, e.state.speed_m_s,
                e.state.mass_kg, e.state.mach);
  std::printf("steps %ld evals %ld restarts %ld samples %zu\n", r.statistics.steps,
              r.statistics.rhs_evaluations, r.statistics.restarts, r.trajectory.size());
  ASSERT_TRUE(r.summary.apogee.has_value());
  ASSERT_TRUE(r.summary.impact.has_value());
}

namespace {

void set_tolerances_everywhere(IntegratorSettings& s, double tolerance) {
  s.relative_tolerance = s.absolute_tolerance = tolerance;
  s.parachute_relative_tolerance = s.parachute_absolute_tolerance = tolerance;
}

// Both flights reach the same apogee bit for bit, and a lands within 2 cm of the reference. NOTE:
// the reference (all-DOPRI5 at 1e-11) is itself within 4e-6 m of the 1e-13 one; what the bound
// holds to is the default parachute tolerance's own error, 7.2 mm measured (docs/performance.md),
// with a factor of about 3 for other step sequences, far inside the study's 1 m criterion.
void expect_same_ascent_and_landing_near(const FlightResult& a, const FlightResult& b,
                                         const FlightResult& reference) {
  ASSERT_TRUE(a.summary.impact && b.summary.impact && reference.summary.impact);
  EXPECT_EQ(a.summary.apogee->time_s, b.summary.apogee->time_s);
  EXPECT_EQ(a.summary.apogee->height_m, b.summary.apogee->height_m);
  EXPECT_LT((a.summary.impact->r_pcpf_m - reference.summary.impact->r_pcpf_m).norm(), 0.02);
}

}  // namespace

// Under a parachute the flight switches to ROS34PW2 once the descent has settled (the settled
// descent is stiff: DOPRI5's step is held near 3.3 V_t/(2g) by stability). Against an all-DOPRI5
// flight at 1e-11, the default flight lands within 2 cm, 2 cm / 5.2 m/s in time (7.2 mm and
// 0.67 ms measured; see expect_same_ascent_and_landing_near). Far fewer evaluations, and the
// ascent is the same flight bit for bit.
TEST(CalistoFlight, StiffDescentStepperAgreesWithTheExplicitOne) {
  const MissionSettings m = test_missions::calisto();
  MissionSettings explicit_only = m;
  explicit_only.integrator.parachute_stepper = explicit_only.integrator.stepper;
  MissionSettings reference = explicit_only;
  set_tolerances_everywhere(reference.integrator, 1e-11);
  const FlightResult r = simulate(m), e = simulate(explicit_only), ref = simulate(reference);
  expect_same_ascent_and_landing_near(r, e, ref);
  ASSERT_TRUE(r.summary.impact && ref.summary.impact);
  EXPECT_NEAR(r.summary.impact->time_s, ref.summary.impact->time_s, 0.02 / 5.2);
  // The settled terminal speed. NOTE: a regression bound, not one derived from the tolerance:
  // L-stable steps annihilate earlier errors, so what remains is the last step's local error,
  // which the parachute tolerance lets be as large as 4e-2 m/s (1e-4 of ICP velocity components
  // near 400 m/s); measured 4.9e-5 m/s, bound at twenty times that.
  EXPECT_NEAR(r.summary.impact->speed_m_s, ref.summary.impact->speed_m_s, 1e-3);
  EXPECT_LT(r.statistics.rhs_evaluations, 0.7 * e.statistics.rhs_evaluations);
}

// The parachute tolerances (default 1e-4) take over at the first opening, after apogee here: the
// ascent is the same flight bit for bit as with 1e-7 throughout, the impact point stays within
// 2 cm of the 1e-11 reference (7.2 mm measured against 1.3 mm; docs/performance.md) and the flight
// needs fewer evaluations (641 against 1065 measured).
TEST(CalistoFlight, ParachuteTolerancesGovernOnlyTheDescent) {
  const MissionSettings m = test_missions::calisto();
  MissionSettings tight = m;
  tight.integrator.parachute_relative_tolerance = m.integrator.relative_tolerance;
  tight.integrator.parachute_absolute_tolerance = m.integrator.absolute_tolerance;
  MissionSettings reference = m;
  set_tolerances_everywhere(reference.integrator, 1e-11);
  const FlightResult r = simulate(m), t = simulate(tight), ref = simulate(reference);
  expect_same_ascent_and_landing_near(r, t, ref);
  expect_same_ascent_and_landing_near(t, r, ref);
  EXPECT_LT(r.statistics.rhs_evaluations, 0.85 * t.statistics.rhs_evaluations);
}
