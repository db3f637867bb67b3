// DormandPrince5 (include/ascent/integration/dormand_prince.hpp) against closed forms and against
// Boost.Odeint's Dormand–Prince, which it replaces: the order of the method (5) and of its dense
// output (4, Shampine 1986), and the same controlled solution as Odeint's within rounding.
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

// The controlled solution agrees with Odeint's dense-output Dormand–Prince (the same tableau and
// controller), which flew every flight before: the same steps to within a few (step sizes are a
// sensitive function of rounding; 268 and 268 measured) and the same state at t = 20 s to within
// one step's tolerance, 1e-9 (6e-11 measured).
TEST(DormandPrince, AgreesWithOdeint) {
  DormandPrince5<2>::Settings s;
  s.absolute_tolerance = s.relative_tolerance = 1e-9;
  s.max_step = 10.0;
  DormandPrince5<2> ours(s);
  namespace odeint = boost::numeric::odeint;
  auto theirs = odeint::make_dense_output(1e-9, 1e-9, 10.0, odeint::runge_kutta_dopri5<Vec2>());
  long n = 0;
  DragPendulum f{&n};
  ours.initialize(f, {1.0, 0.0}, 0.0, 1e-3);
  theirs.initialize(Vec2{1.0, 0.0}, 0.0, 1e-3);
  int ours_steps = 0, theirs_steps = 0;
  while (ours.current_time() < 20.0) {
    ours.do_step(f, 20.0);
    ++ours_steps;
  }
  while (theirs.current_time() < 20.0) {
    theirs.do_step(f);
    ++theirs_steps;
  }
  Vec2 at20;
  theirs.calc_state(20.0, at20);
  EXPECT_NEAR(ours_steps, theirs_steps, 3);
  EXPECT_LT(distance(ours.current_state(), at20), 1e-9);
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
