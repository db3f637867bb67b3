// ROS34PW2 (include/ascent/integration/rosenbrock_w.hpp) against closed forms: its order (3), the
// W property (order kept with a stale W), L-stability on the Prothero–Robinson problem, and the
// order of its Hermite dense output. Reference: Rang & Angermann, BIT 45 (2005) 761–787;
// Prothero & Robinson, Math. Comp. 28 (1974) 145–162.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "../support/ode_problems.hpp"
#include "ascent/integration/rosenbrock_w.hpp"

using namespace ascent;

using namespace ascent::test_problems;

namespace {

RosenbrockW34<2>::Settings refreshing_every(int steps) {
  RosenbrockW34<2>::Settings s;
  s.jacobian_refresh_steps = steps;
  return s;
}

}  // namespace

TEST(RosenbrockW, IsThirdOrder) {
  // NOTE: 3 ± 0.15: the asymptotic regime at h = 0.1 … 0.025 on this problem (3.05 measured).
  EXPECT_NEAR(observed_order<RosenbrockW34<2>>(refreshing_every(1), 0.1), 3.0, 0.15);
}

TEST(RosenbrockW, KeepsItsOrderWithAStaleJacobian) {
  // W formed once at t = 0 and never again: a W-method's order does not depend on W.
  EXPECT_NEAR(observed_order<RosenbrockW34<2>>(refreshing_every(1'000'000), 0.1), 3.0, 0.15);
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
  auto fly = [](double tolerance, int& steps) {
    RosenbrockW34<1>::Settings s;
    s.absolute_tolerance = s.relative_tolerance = tolerance;
    RosenbrockW34<1> stepper(s);
    long n = 0;
    Stiff f{&n};
    stepper.initialize(f, {1.0}, 0.0, 1e-3);
    steps = 0;
    double worst = 0.0;
    while (stepper.current_time() < 10.0) {
      stepper.do_step(f, 10.0);
      ++steps;
      worst =
          std::max(worst, std::abs(stepper.current_state()[0] - std::cos(stepper.current_time())));
    }
    EXPECT_EQ(stepper.current_time(), 10.0);  // landed exactly on the limit
    return worst;
  };
  // The exact solution is the reference, so what is tested is tolerance proportionality: the
  // global error stays a small multiple of the per-step tolerance (measured 1.1×, 15× and 17× at
  // 1e-6, 1e-8 and 1e-10; the steps there are up to 1 s long) and falls with it (by 7.5× and
  // 87× measured; at 1e-6 the whole 10 s takes 7 steps).
  int steps = 0;
  double previous = 0.0;
  for (double tolerance : {1e-6, 1e-8, 1e-10}) {
    const double error = fly(tolerance, steps);
    EXPECT_LT(error, 30.0 * tolerance) << tolerance;
    if (previous > 0.0) {
      EXPECT_LT(error, previous / 5.0) << tolerance;
    }
    previous = error;
    EXPECT_LT(steps, 200) << tolerance;  // 63 measured at 1e-10; an explicit method: 3e6
  }
}

// With the system's own Jacobian, W is that of every step's start and costs no evaluation of f:
// 4 per accepted step (3 stages and the end point) and 3 per rejected one, one Jacobian per
// accepted step (a retry keeps it: it is already of the step's start); and the accuracy on
// Prothero–Robinson is that of the difference-quotient W.
TEST(RosenbrockW, UsesTheSystemsOwnJacobianAtEveryStep) {
  struct StiffWithJacobian {
    long* evaluations;
    long* jacobians;
    void operator()(const std::array<double, 1>& y, std::array<double, 1>& dy, double t) const {
      ++*evaluations;
      dy[0] = -1e6 * (y[0] - std::cos(t)) - std::sin(t);
    }
    void jacobian(const std::array<double, 1>&, double, Eigen::Matrix<double, 1, 1>& J) const {
      ++*jacobians;
      J(0, 0) = -1e6;
    }
  };
  RosenbrockW34<1>::Settings s;
  s.absolute_tolerance = s.relative_tolerance = 1e-8;
  RosenbrockW34<1> stepper(s);
  long evaluations = 0, jacobians = 0;
  StiffWithJacobian f{&evaluations, &jacobians};
  stepper.initialize(f, {1.0}, 0.0, 1e-3);
  long steps = 0, rejected = 0;
  double worst = 0.0;
  while (stepper.current_time() < 10.0) {
    rejected += stepper.do_step(f, 10.0);
    ++steps;
    worst =
        std::max(worst, std::abs(stepper.current_state()[0] - std::cos(stepper.current_time())));
  }
  EXPECT_EQ(evaluations, 1 + 4 * steps + 3 * rejected);
  EXPECT_EQ(jacobians, steps);
  EXPECT_LT(worst, 30.0 * 1e-8);
  EXPECT_LT(steps, 200);
}

// The cubic Hermite interpolant is exact at the ends and O(h⁴) inside, like the step itself: on
// y' = y the error at mid-step falls 16-fold when h halves.
TEST(RosenbrockW, DenseOutputIsFourthOrderInsideAStep) {
  double end_error = 0.0;
  const double coarse = mid_step_error<RosenbrockW34<1>>(0.1, end_error);
  EXPECT_EQ(end_error, 0.0);
  const double fine = mid_step_error<RosenbrockW34<1>>(0.05, end_error);
  EXPECT_NEAR(std::log2(coarse / fine), 4.0, 0.3);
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

// The second-order solve against Eigen's LU of the whole I − g W, for a W of the structure it
// assumes (a trajectory's position, velocity and mass: n = 3, N = 7) with dense blocks A, B, C,
// at stage factors g from a millisecond step to 13 s (Calisto's 30 s steps under its main
// parachute, γ = 0.436) and beyond. NOTE: either solution is backward stable, so each is within
// a few ulps times the condition number κ of I − g W of the exact one (in the ∞-norm, κ = 1.01 to
// 8.4e3 here); the bound is ten ulps times κ (measured at most 2.1e-16 in k and 1.9e-16 in the
// residual).
TEST(SecondOrderSolve, SolvesLikeTheFullFactorization) {
  using Matrix7 = Eigen::Matrix<double, 7, 7>;
  Matrix7 w = Matrix7::Zero();
  w.block<3, 3>(0, 3).setIdentity();
  w.block<3, 3>(3, 0) << -1.2e-6, 3e-7, 1e-4,  //
      2e-7, -1.1e-6, -4e-5,                    //
      1e-4, -3e-5, 2.5e-6;
  w.block<3, 3>(3, 3) << -2.1, 0.4, -0.3,  //
      0.4, -1.7, 0.2,                      //
      -0.3, 0.2, -3.9;
  w.block<3, 1>(3, 6) << 0.05, -0.02, 0.6;
  const Eigen::Matrix<double, 7, 1> r(1.0, -2.0, 0.5, 3.0, -0.25, 4.0, 0.125);
  for (const double g : {1e-3, 0.1, 1.0, 13.0, 100.0}) {
    const Matrix7 m = Matrix7::Identity() - g * w;
    const auto infinity_norm = [](const Matrix7& a) {
      return a.cwiseAbs().rowwise().sum().maxCoeff();
    };
    const double kappa = infinity_norm(m) * infinity_norm(m.inverse());
    const double bound = 10.0 * std::numeric_limits<double>::epsilon() * kappa;
    const Eigen::Matrix<double, 7, 1> expected = m.partialPivLu().solve(r);
    const Eigen::Matrix<double, 7, 1> k = SecondOrderSolve<7, 3>(w, g).solve(r);
    EXPECT_LT((k - expected).norm(), bound * expected.norm()) << g;
    EXPECT_LT((m * k - r).norm(), bound * r.norm()) << g;
    EXPECT_EQ(k(6), r(6)) << g;  // the mass row is the identity's
  }
}
