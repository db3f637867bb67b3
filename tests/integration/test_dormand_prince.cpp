// DormandPrince5 (include/ascent/integration/dormand_prince.hpp) against closed forms and against
// Boost.Odeint's Dormand–Prince, which it replaces: the order of the method (5) and of its dense
// output (4, Shampine 1986), and a controlled solution as good as Odeint's.
#include <gtest/gtest.h>

#include <boost/numeric/odeint.hpp>
#include <cmath>

#include "../support/ode_problems.hpp"
#include "ascent/integration/dormand_prince.hpp"

using namespace ascent;

using namespace ascent::test_problems;

TEST(DormandPrince, IsFifthOrder) {
  // NOTE: 5 ± 0.3: the asymptotic regime at h = 0.2 … 0.05 on this problem.
  EXPECT_NEAR(observed_order<DormandPrince5<2>>({}, 0.2), 5.0, 0.3);
}

// y' = y: at mid-step the dense output's error falls about 32-fold when h halves (the interpolant
// is 4th order over a flight, 5th order locally), and it is the step's end state at the end.
TEST(DormandPrince, DenseOutputIsAccurateInsideAStep) {
  double end_error = 0.0;
  const double coarse = mid_step_error<DormandPrince5<1>>(0.2, end_error);
  EXPECT_LT(end_error, 1e-15);  // NOTE: the interpolant's weights at θ = 1 are b's, rounded
  const double fine = mid_step_error<DormandPrince5<1>>(0.1, end_error);
  EXPECT_GT(std::log2(coarse / fine), 4.5);
}

// The controlled solution against Boost.Odeint's Dormand–Prince, which it replaces: the same
// tableau and controller, except that a step is not lengthened right after a rejection (as in
// Hairer & Wanner's DOPRI5 code). About as many steps (272 against 268 measured, 17 rejected;
// bound 3%), and the state at t = 20 s at least as close to a reference flown at 1e-13 as
// Odeint's (1.6e-8 against 5.1e-8 measured), and within what the steps' local errors add up to
// at most: 1e-9 (the tolerance, on states of order 1) for each of some 270 steps.
TEST(DormandPrince, AgreesWithOdeint) {
  namespace odeint = boost::numeric::odeint;
  const auto fly_odeint = [](double tolerance, int& steps) {
    auto stepper =
        odeint::make_dense_output(tolerance, tolerance, 10.0, odeint::runge_kutta_dopri5<Vec2>());
    long n = 0;
    DragPendulum f{&n};
    stepper.initialize(Vec2{1.0, 0.0}, 0.0, 1e-3);
    steps = 0;
    while (stepper.current_time() < 20.0) {
      stepper.do_step(f);
      ++steps;
    }
    Vec2 at20;
    stepper.calc_state(20.0, at20);
    return at20;
  };
  int reference_steps = 0, theirs_steps = 0;
  const Vec2 reference = fly_odeint(1e-13, reference_steps);
  const Vec2 theirs = fly_odeint(1e-9, theirs_steps);

  DormandPrince5<2>::Settings s;
  s.absolute_tolerance = s.relative_tolerance = 1e-9;
  s.max_step = 10.0;
  DormandPrince5<2> ours(s);
  long n = 0;
  DragPendulum f{&n};
  ours.initialize(f, {1.0, 0.0}, 0.0, 1e-3);
  int ours_steps = 0;
  while (ours.current_time() < 20.0) {
    ours.do_step(f, 20.0);
    ++ours_steps;
  }
  EXPECT_NEAR(ours_steps, theirs_steps, 0.03 * theirs_steps);
  const double ours_error = distance(ours.current_state(), reference);
  EXPECT_LE(ours_error, distance(theirs, reference));
  EXPECT_LT(ours_error, 1e-9 * ours_steps);
}

TEST(DormandPrince, LandsExactlyOnTheLimit) {
  DormandPrince5<2>::Settings s;
  DormandPrince5<2> stepper(s);
  long n = 0;
  DragPendulum f{&n};
  stepper.initialize(f, {1.0, 0.0}, 0.0, 0.7);
  while (stepper.current_time() < 0.3) stepper.do_step(f, 0.3);
  EXPECT_EQ(stepper.current_time(), 0.3);
}
