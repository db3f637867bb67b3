// Small test problems and measurements shared by the stepper tests (tests/integration): the
// observed order of a method from fixed steps (Richardson: no exact solution needed) and the error
// of its dense output at mid-step on y' = y.
#pragma once

#include <array>
#include <cmath>

namespace ascent::test_problems {

using Vec2 = std::array<double, 2>;

// A damped, driven pendulum: nonlinear, non-autonomous, C∞.
struct SmoothPendulum {
  long* evaluations;
  void operator()(const Vec2& y, Vec2& dy, double t) const {
    ++*evaluations;
    dy = {y[1], -std::sin(y[0]) - 0.3 * y[1] + 0.1 * std::cos(t)};
  }
};

// The same with quadratic damping |y'| y', like drag: only C1 where y' = 0, so it lowers the
// observed order, but it is what controlled flights see.
struct DragPendulum {
  long* evaluations;
  void operator()(const Vec2& y, Vec2& dy, double t) const {
    ++*evaluations;
    dy = {y[1], -std::sin(y[0]) - 0.3 * y[1] * std::abs(y[1]) + 0.1 * std::cos(t)};
  }
};

// y' = y.
struct Growth {
  long* evaluations;
  void operator()(const std::array<double, 1>& y, std::array<double, 1>& dy, double) const {
    ++*evaluations;
    dy[0] = y[0];
  }
};

inline double distance(const Vec2& a, const Vec2& b) {
  return std::hypot(a[0] - b[0], a[1] - b[1]);
}

// Settings that make every step exactly h: a tolerance no step can fail, a largest step of h.
template <class Settings>
Settings fixed_steps(Settings s, double h) {
  s.absolute_tolerance = s.relative_tolerance = 1e300;
  s.max_step = h;
  return s;
}

// The smooth pendulum flown from (1, 0) over 2 s in steps of h.
template <class Stepper>
Vec2 fly_fixed(const typename Stepper::Settings& s, double h) {
  Stepper stepper(fixed_steps(s, h));
  long n = 0;
  SmoothPendulum f{&n};
  stepper.initialize(f, {1.0, 0.0}, 0.0, h);
  const int steps = static_cast<int>(std::lround(2.0 / h));
  for (int i = 0; i < steps; ++i) stepper.do_step(f, (i + 1) * h);
  return stepper.current_state();
}

// The observed order from steps h, h/2 and h/4.
template <class Stepper>
double observed_order(const typename Stepper::Settings& s, double h) {
  const Vec2 y1 = fly_fixed<Stepper>(s, h), y2 = fly_fixed<Stepper>(s, h / 2),
             y3 = fly_fixed<Stepper>(s, h / 4);
  return std::log2(distance(y1, y2) / distance(y2, y3));
}

// The dense output's error at mid-step of one step of h on y' = y, y(0) = 1 (exact: e^(h/2)).
// `end_error` receives the dense output's distance from the step's own end state.
template <class Stepper>
double mid_step_error(double h, double& end_error) {
  Stepper stepper(fixed_steps(typename Stepper::Settings{}, h));
  long n = 0;
  Growth f{&n};
  stepper.initialize(f, {1.0}, 0.0, h);
  stepper.do_step(f, h);
  std::array<double, 1> mid, end;
  // NOTE: a dense output with stages of its own (DOP853's) takes the system.
  if constexpr (requires { stepper.calc_state(f, h, end); }) {
    stepper.calc_state(f, 0.5 * h, mid);
    stepper.calc_state(f, h, end);
  } else {
    stepper.calc_state(0.5 * h, mid);
    stepper.calc_state(h, end);
  }
  end_error = std::abs(end[0] - stepper.current_state()[0]);
  return std::abs(mid[0] - std::exp(0.5 * h));
}

}  // namespace ascent::test_problems
