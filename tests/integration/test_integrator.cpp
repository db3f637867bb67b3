// Integrator (include/ascent/integration/integrator.hpp): a restart at a kink from the point the
// last step ended at costs no evaluation and carries the step on, for the same stepper or the
// other; a fresh start evaluates its f once; a change of tolerances takes effect from the next
// step. On y' = y in every component, exact y = e^t.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "ascent/integration/integrator.hpp"

using namespace ascent;

namespace {

struct Growth7 {
  using State = std::array<double, 7>;
  long* evaluations = nullptr;
  void operator()(const State& y, State& dy, double) const {
    ++*evaluations;
    dy = y;
  }
};

IntegratorSettings settings(double tolerance) {
  IntegratorSettings s;
  s.relative_tolerance = s.absolute_tolerance = tolerance;
  return s;
}

/// Starts `integ` afresh at y = 1, t = 0 with `kind`, counting evaluations in n.
void start_at_one(Integrator<Growth7>& integ, long& n, StepperKind kind) {
  Growth7::State y0;
  y0.fill(1.0);
  integ.initialize(Growth7{&n}, y0, 0.0, false, kind);
}

double fly_to(Integrator<Growth7>& integ, double t_end) {
  while (integ.current_time() < t_end) integ.step(t_end);
  return integ.current_state()[0];
}

}  // namespace

TEST(Integrator, ARestartAtAKinkFromTheEndPointCostsNoEvaluation) {
  for (const StepperKind kind : {StepperKind::dopri5, StepperKind::dop853, StepperKind::ros34pw2}) {
    long n = 0;
    Integrator<Growth7> integ(settings(1e-9));
    start_at_one(integ, n, kind);
    const double at_one = fly_to(integ, 1.0);
    EXPECT_EQ(integ.current_time(), 1.0);  // landed on the kink
    const long before = n;
    integ.initialize(Growth7{&n}, integ.current_state(), 1.0, true, kind);
    EXPECT_EQ(n, before) << "the last stage is f at the kink";
    const double at_two = fly_to(integ, 2.0);
    EXPECT_NEAR(at_one, std::exp(1.0), 1e-7 * std::exp(1.0));
    EXPECT_NEAR(at_two, std::exp(2.0), 1e-7 * std::exp(2.0));
    // From another state (a jump) the restart evaluates f again.
    Growth7::State jumped = integ.current_state();
    jumped[6] += 1.0;
    const long before_jump = n;
    integ.initialize(Growth7{&n}, jumped, 2.0, true, kind);
    EXPECT_GT(n, before_jump);
  }
}

// A change of stepper at the end point (the switch to ROS34PW2 under a parachute) takes the last
// step's f there, as a kink does; and a start after a jump evaluates f(t0, x0) once, for the
// starting step and the first stage both (it had been evaluated twice).
TEST(Integrator, AChangeOfStepperAndAFreshStartEvaluateTheStartOnce) {
  long n = 0;
  Integrator<Growth7> integ(settings(1e-9));
  start_at_one(integ, n, StepperKind::dopri5);
  EXPECT_EQ(n, 2) << "the starting step's two evaluations, the first of them f(t0, x0)";
  fly_to(integ, 1.0);
  const long before_trial = n;
  integ.stiff_step_accepted(0.1);  // accepted or not: what it costs is the question here
  EXPECT_EQ(n - before_trial, 3 + 7) << "the trial's three stages and its W by differences";
  const long before = n;
  integ.initialize(Growth7{&n}, integ.current_state(), 1.0, true, StepperKind::ros34pw2);
  EXPECT_EQ(n, before) << "DOPRI5's last stage is f where ROS34PW2 starts";
  fly_to(integ, 2.0);
  EXPECT_NEAR(integ.current_state()[0], std::exp(2.0), 1e-6 * std::exp(2.0));
}

TEST(Integrator, LooserTolerancesTakeEffectFromTheNextStep) {
  long n = 0;
  Integrator<Growth7> integ(settings(1e-10));
  start_at_one(integ, n, StepperKind::dopri5);
  fly_to(integ, 1.0);
  const long tight_steps = integ.steps();
  integ.set_tolerances(1e-4, 1e-4);
  fly_to(integ, 2.0);
  const long loose_steps = integ.steps() - tight_steps;
  EXPECT_LT(3 * loose_steps, tight_steps);  // the step grows by up to 5 per step
  EXPECT_NEAR(integ.current_state()[0], std::exp(2.0), 1e-3 * std::exp(2.0));
}
