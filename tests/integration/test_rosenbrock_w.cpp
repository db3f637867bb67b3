// ROS34PW2 (include/ascent/integration/rosenbrock_w.hpp) against closed forms: its order (3), the
// W property (order kept with a stale W), L-stability on the Prothero–Robinson problem, and the
// order of its Hermite dense output. Reference: Rang & Angermann, BIT 45 (2005) 761–787;
// Prothero & Robinson, Math. Comp. 28 (1974) 145–162.
#include <gtest/gtest.h>

#include <cmath>

#include "ascent/integration/rosenbrock_w.hpp"

using namespace ascent;

namespace {

using Vec2 = std::array<double, 2>;

// A damped, driven pendulum: nonlinear, non-autonomous, smooth.
struct Pendulum {
  long* evaluations;
  void operator()(const Vec2& y, Vec2& dy, double t) const {
    ++*evaluations;
    dy = {y[1], -std::sin(y[0]) - 0.3 * y[1] * std::abs(y[1]) + 0.1 * std::cos(t)};
  }
};

// Fixed steps of h: a tolerance no step can fail and a largest step of h.
Vec2 fly_fixed(double h, int steps, int jacobian_refresh_steps) {
  RosenbrockW34<2>::Settings s;
  s.absolute_tolerance = s.relative_tolerance = 1e300;
  s.max_step = h;
  s.jacobian_refresh_steps = jacobian_refresh_steps;
  RosenbrockW34<2> stepper(s);
  long n = 0;
  Pendulum f{&n};
  stepper.initialize(f, {1.0, 0.0}, 0.0, h);
  for (int i = 0; i < steps; ++i) stepper.do_step(f, (i + 1) * h);
  return stepper.current_state();
}

double distance(const Vec2& a, const Vec2& b) { return std::hypot(a[0] - b[0], a[1] - b[1]); }

// Observed order from three step sizes h, h/2, h/4 (Richardson: no exact solution needed).
double observed_order(int jacobian_refresh_steps) {
  const Vec2 y1 = fly_fixed(2.0 / 20, 20, jacobian_refresh_steps);
  const Vec2 y2 = fly_fixed(2.0 / 40, 40, jacobian_refresh_steps);
  const Vec2 y3 = fly_fixed(2.0 / 80, 80, jacobian_refresh_steps);
  return std::log2(distance(y1, y2) / distance(y2, y3));
}

}  // namespace

TEST(RosenbrockW, IsThirdOrder) {
  // NOTE: 3 ± 0.15: the asymptotic regime at h = 0.1 … 0.025 on this problem (3.05 measured).
  EXPECT_NEAR(observed_order(1), 3.0, 0.15);
}

TEST(RosenbrockW, KeepsItsOrderWithAStaleJacobian) {
  // W formed once at t = 0 and never again: a W-method's order does not depend on W.
  EXPECT_NEAR(observed_order(1'000'000), 3.0, 0.15);
}

// Prothero–Robinson: y' = λ (y − cos t) − sin t, y(0) = 1, exact y = cos t, λ = −10⁶. An explicit
// method would need |hλ| < 3.3 (3·10⁶ steps for 10 s); an L-stable one steps by accuracy alone.
TEST(RosenbrockW, StiffProtheroRobinsonByAccuracyAlone) {
  struct Stiff {
    long* evaluations;
    void operator()(const std::array<double, 1>& y, std::array<double, 1>& dy, double t) const {
      ++*evaluations;
      dy[0] = -1e6 * (y[0] - std::cos(t)) - std::sin(t);
    }
  };
  RosenbrockW34<1>::Settings s;
  s.absolute_tolerance = s.relative_tolerance = 1e-8;
  RosenbrockW34<1> stepper(s);
  long n = 0;
  Stiff f{&n};
  stepper.initialize(f, {1.0}, 0.0, 1e-3);
  int steps = 0;
  double worst = 0.0;
  while (stepper.current_time() < 10.0) {
    stepper.do_step(f, 10.0);
    ++steps;
    worst = std::max(worst, std::abs(stepper.current_state()[0] - std::cos(stepper.current_time())));
  }
  EXPECT_EQ(stepper.current_time(), 10.0);  // landed exactly on the limit
  EXPECT_LT(worst, 1e-6);  // NOTE: global error, 15 × the per-step tolerance (1.5e-7 measured)
  EXPECT_LT(steps, 2000) << steps;
}

// The cubic Hermite interpolant is exact at the ends and O(h⁴) inside, like the step itself: on
// y' = y the error at mid-step falls 16-fold when h halves.
TEST(RosenbrockW, DenseOutputIsFourthOrderInsideAStep) {
  struct Growth {
    long* evaluations;
    void operator()(const std::array<double, 1>& y, std::array<double, 1>& dy, double) const {
      ++*evaluations;
      dy[0] = y[0];
    }
  };
  auto mid_step_error = [](double h) {
    RosenbrockW34<1>::Settings s;
    s.absolute_tolerance = s.relative_tolerance = 1e300;
    s.max_step = h;
    RosenbrockW34<1> stepper(s);
    long n = 0;
    Growth f{&n};
    stepper.initialize(f, {1.0}, 0.0, h);
    stepper.do_step(f, h);
    std::array<double, 1> mid, end;
    stepper.calc_state(0.5 * h, mid);
    stepper.calc_state(h, end);
    EXPECT_EQ(end[0], stepper.current_state()[0]);
    return std::abs(mid[0] - std::exp(0.5 * h));
  };
  const double ratio = mid_step_error(0.1) / mid_step_error(0.05);
  EXPECT_NEAR(std::log2(ratio), 4.0, 0.3);
}

TEST(RosenbrockW, StepUnderflowIsAnError) {
  struct Blowup {
    long* evaluations;
    void operator()(const std::array<double, 1>& y, std::array<double, 1>& dy, double) const {
      ++*evaluations;
      dy[0] = std::isfinite(y[0]) && y[0] < 1e10 ? y[0] * y[0] : std::nan("");
    }
  };
  RosenbrockW34<1>::Settings s;
  RosenbrockW34<1> stepper(s);
  long n = 0;
  Blowup f{&n};
  stepper.initialize(f, {1.0}, 0.0, 0.1);
  // y = 1/(1 − t) leaves every bound at t = 1.
  EXPECT_THROW(
      {
        while (stepper.current_time() < 2.0) stepper.do_step(f, 2.0);
      },
      DomainError);
}

// The small LU against Eigen's on a matrix that needs pivoting (a zero leading entry).
TEST(SmallLU, SolvesLikeEigenWithPivoting) {
  Eigen::Matrix<double, 4, 4> a;
  a << 0.0, 2.0, -1.0, 3.0,  //
      4.0, 1.0, 0.5, -2.0,   //
      -1.0, 3.0, 2.0, 1.0,   //
      2.0, -1.0, 4.0, 0.25;
  const Eigen::Matrix<double, 4, 1> b(1.0, -2.0, 0.5, 3.0);
  const Eigen::Matrix<double, 4, 1> x = SmallLU<4>(a).solve(b);
  const Eigen::Matrix<double, 4, 1> expected = a.partialPivLu().solve(b);
  EXPECT_LT((x - expected).norm(), 1e-14);
  EXPECT_LT((a * x - b).norm(), 1e-14);
}
