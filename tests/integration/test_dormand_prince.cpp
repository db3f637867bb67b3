// DormandPrince5 (include/ascent/integration/dormand_prince.hpp) against closed forms and against
// Boost.Odeint's Dormand–Prince, which it replaces: the order of the method (5) and of its dense
// output (4, Shampine 1986), and the same controlled solution as Odeint's within rounding.
#include <gtest/gtest.h>

#include <boost/numeric/odeint.hpp>
#include <cmath>

#include "ascent/integration/dormand_prince.hpp"

using namespace ascent;

namespace {

using Vec2 = std::array<double, 2>;

struct Pendulum {
  long* evaluations;
  void operator()(const Vec2& y, Vec2& dy, double t) const {
    ++*evaluations;
    dy = {y[1], -std::sin(y[0]) - 0.3 * y[1] * std::abs(y[1]) + 0.1 * std::cos(t)};
  }
};

// The same, smooth (C∞): for the order test (|y'| y' is only C1 where y' = 0, which lowers the
// observed order).
struct SmoothPendulum {
  long* evaluations;
  void operator()(const Vec2& y, Vec2& dy, double t) const {
    ++*evaluations;
    dy = {y[1], -std::sin(y[0]) - 0.3 * y[1] + 0.1 * std::cos(t)};
  }
};

// Fixed steps of h (a tolerance no step can fail, a largest step of h).
DormandPrince5<2> fixed(double h) {
  DormandPrince5<2>::Settings s;
  s.absolute_tolerance = s.relative_tolerance = 1e300;
  s.max_step = h;
  return DormandPrince5<2>(s);
}

Vec2 fly_fixed(double h, int steps) {
  DormandPrince5<2> stepper = fixed(h);
  long n = 0;
  SmoothPendulum f{&n};
  stepper.initialize(f, {1.0, 0.0}, 0.0, h);
  for (int i = 0; i < steps; ++i) stepper.do_step(f, (i + 1) * h);
  return stepper.current_state();
}

double distance(const Vec2& a, const Vec2& b) { return std::hypot(a[0] - b[0], a[1] - b[1]); }

}  // namespace

TEST(DormandPrince, IsFifthOrder) {
  const Vec2 y1 = fly_fixed(0.2, 10), y2 = fly_fixed(0.1, 20), y3 = fly_fixed(0.05, 40);
  // NOTE: 5 ± 0.3: the asymptotic regime at h = 0.2 … 0.05 on this problem.
  EXPECT_NEAR(std::log2(distance(y1, y2) / distance(y2, y3)), 5.0, 0.3);
}

// y' = y: the dense output's error at mid-step falls about 32-fold (5th order locally, the
// interpolant being 4th order globally) when h halves, and it is exact at the step's ends.
TEST(DormandPrince, DenseOutputIsAccurateInsideAStep) {
  struct Growth {
    long* evaluations;
    void operator()(const std::array<double, 1>& y, std::array<double, 1>& dy, double) const {
      ++*evaluations;
      dy[0] = y[0];
    }
  };
  auto mid_step_error = [](double h) {
    DormandPrince5<1>::Settings s;
    s.absolute_tolerance = s.relative_tolerance = 1e300;
    s.max_step = h;
    DormandPrince5<1> stepper(s);
    long n = 0;
    Growth f{&n};
    stepper.initialize(f, {1.0}, 0.0, h);
    stepper.do_step(f, h);
    std::array<double, 1> mid, end;
    stepper.calc_state(0.5 * h, mid);
    stepper.calc_state(h, end);
    EXPECT_NEAR(end[0], stepper.current_state()[0], 1e-15);
    return std::abs(mid[0] - std::exp(0.5 * h));
  };
  const double order = std::log2(mid_step_error(0.2) / mid_step_error(0.1));
  EXPECT_GT(order, 4.5);
}

// The controlled solution agrees with Odeint's dense-output Dormand–Prince (the same tableau and
// controller) that flew every flight before: the same number of steps to within a few (step
// sizes are a sensitive function of rounding) and the same state at t = 20 s to within the
// tolerance's reach (1e-9 per step, 1e-7 over the flight).
TEST(DormandPrince, AgreesWithOdeint) {
  DormandPrince5<2>::Settings s;
  s.absolute_tolerance = s.relative_tolerance = 1e-9;
  s.max_step = 10.0;
  DormandPrince5<2> ours(s);
  namespace odeint = boost::numeric::odeint;
  auto theirs = odeint::make_dense_output(1e-9, 1e-9, 10.0, odeint::runge_kutta_dopri5<Vec2>());
  long n = 0;
  Pendulum f{&n};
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
  EXPECT_LT(distance(ours.current_state(), at20), 1e-7);
}

TEST(DormandPrince, LandsExactlyOnTheLimit) {
  DormandPrince5<2>::Settings s;
  DormandPrince5<2> stepper(s);
  long n = 0;
  Pendulum f{&n};
  stepper.initialize(f, {1.0, 0.0}, 0.0, 0.7);
  while (stepper.current_time() < 0.3) stepper.do_step(f, 0.3);
  EXPECT_EQ(stepper.current_time(), 0.3);
}
