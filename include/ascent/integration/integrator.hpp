// One interface over the steppers ascent uses, with dense output for events and
// output sampling, and steps that land exactly on a given time (discontinuities are never stepped
// across: the caller restarts there).
//
//  - dopri5: Dormand & Prince (1980) 5(4) with its native 4th-order dense output (Shampine 1986),
//    dormand_prince.hpp; error control per component on |err| ≤ abs + rel (|x| + h |ẋ|).
//  - dop853: Dormand–Prince 8(5,3) (Hairer, Nørsett & Wanner 1993, §II.5) with its 7th-order dense
//    output (§II.6), dop853.hpp; the same error scale as dopri5.
//  - rk4: classical Runge–Kutta, fixed step; inside a step likewise by re-stepping.
//  - ros34pw2: the Rosenbrock-W method of rosenbrock_w.hpp (stiff phases), Hermite dense output.
//
// State is a fixed-size std::array: stepping allocates nothing.
#pragma once

#include <algorithm>
#include <boost/numeric/odeint.hpp>

#include <array>

#include "ascent/integration/dop853.hpp"
#include "ascent/integration/dormand_prince.hpp"
#include "ascent/integration/integrator_settings.hpp"
#include "ascent/integration/rosenbrock_w.hpp"
#include "ascent/math/types.hpp"

namespace ascent {

// NOTE: GCC 12 reports Odeint's stepper copy constructors (buffers filled on first use) as
// (-Wmaybe-)uninitialized when they are inlined here: they copy scratch buffers that are always
// written before they are read.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wuninitialized"
#endif

/// System: the right-hand side, a function object with its State (a std::array) as
/// System::State; its dimension is the steppers' (a longer state changes no integrator).
template <class System>
class Integrator {
 public:
  using State = typename System::State;
  static constexpr std::size_t N = std::tuple_size_v<State>;

  explicit Integrator(const IntegratorSettings& s)
      : settings_(s),
        dopri5_({s.absolute_tolerance, s.relative_tolerance, s.max_step_s}),
        dop853_({s.absolute_tolerance, s.relative_tolerance, s.max_step_s}),
        rosenbrock_(typename RosenbrockW34<N>::Settings{
            {s.absolute_tolerance, s.relative_tolerance, s.max_step_s}}),
        kind_(s.stepper) {
    if (!(s.relative_tolerance > 0.0 && s.absolute_tolerance >= 0.0 &&
          s.parachute_relative_tolerance > 0.0 && s.parachute_absolute_tolerance >= 0.0))
      throw DomainError("integrator tolerances must be > 0");
    if (!(s.initial_step_s >= 0.0 && s.max_step_s > 0.0 && s.fixed_step_s > 0.0))
      throw DomainError("integrator step sizes must be > 0 s (initial step: >= 0 s)");
  }

  /// Starts (or restarts) at (t, x). keep_step: continue with the step the controller last
  /// proposed (a restart at a kink, such as a thrust-curve node); otherwise start again from the
  /// initial step (a jump in the forces: ignition, burnout, a parachute opening).
  /// kind: the stepper for this segment. same_derivative: false where the forces changed a little
  /// (a guidance update): the step carries over, but f is evaluated again at the start.
  void initialize(System system, const State& x, double t, bool keep_step, StepperKind kind,
                  bool same_derivative = true) {
    // NOTE: at a kink the derivative is continuous: where the restart is from the very point the
    // last step ended at (a thrust-curve node it landed on), that step's last stage is f there,
    // for the same stepper or the other one (a change of stepper is a kink too).
    const bool at_end_point = keep_step && same_derivative && started_ && t == t_ && x == x_;
    const State* f_end = at_end_point ? end_derivative() : nullptr;
    started_ = true;
    if (at_end_point && kind == kind_ && kind_ != StepperKind::rk4) {
      system_ = system;
      t_prev_ = t;
      x_prev_ = x;
      dt_ = std::min(dt_, settings_.max_step_s);
      if (kind_ == StepperKind::dopri5) dopri5_.continue_at_kink(dt_);
      if (kind_ == StepperKind::dop853) dop853_.continue_at_kink(dt_);
      if (kind_ == StepperKind::ros34pw2) rosenbrock_.continue_at_kink(dt_);
      return;
    }
    kind_ = kind;
    system_ = system;
    t_prev_ = t_ = t;
    x_prev_ = x_ = x;
    // NOTE: after a jump, a large carried-over step would send the trial stages to absurd states
    // (far outside the flight) before the controller rejects it.
    State f0;
    if (!(keep_step && dt_ > 0.0)) {
      if (settings_.initial_step_s > 0.0) {
        dt_ = settings_.initial_step_s;
      } else {
        // NOTE: its f(t, x) is the start's too, which is then not evaluated again.
        dt_ = starting_step(x, t, f_end, f0);
        f_end = &f0;
      }
    }
    dt_ = std::min(dt_, settings_.max_step_s);
    if (kind_ == StepperKind::dopri5) dopri5_.initialize(system_, x, t, dt_, f_end);
    if (kind_ == StepperKind::dop853) dop853_.initialize(system_, x, t, dt_, f_end);
    if (kind_ == StepperKind::ros34pw2) rosenbrock_.initialize(system_, x, t, dt_, f_end);
  }

  /// Changes the error tolerances of the adaptive steppers from the next step on.
  void set_tolerances(double absolute, double relative) {
    dopri5_.set_tolerances(absolute, relative);
    dop853_.set_tolerances(absolute, relative);
    rosenbrock_.set_tolerances(absolute, relative);
  }

  /// One step, ending at most at t_limit (> current time). Afterwards the interval
  /// [previous_time(), current_time()] holds dense output.
  void step(double t_limit) {
    t_prev_ = t_;
    x_prev_ = x_;
    const double remaining = t_limit - t_;
    switch (kind_) {
      case StepperKind::ros34pw2:
        adaptive_step(rosenbrock_, t_limit);
        break;
      case StepperKind::dopri5:
        adaptive_step(dopri5_, t_limit);
        break;
      case StepperKind::dop853:
        adaptive_step(dop853_, t_limit);
        break;
      case StepperKind::rk4: {
        const double dt = std::min(settings_.fixed_step_s, remaining);
        rk4_.do_step(system_, x_, t_, dt);
        t_ = dt >= remaining ? t_limit : t_ + dt;
        ++steps_;
        break;
      }
    }
  }

  /// The state at t in [previous_time(), current_time()].
  void state_at(double t, State& out) {
    if (t == t_) {
      out = x_;
      return;
    }
    if (t == t_prev_) {
      out = x_prev_;
      return;
    }
    switch (kind_) {
      case StepperKind::dopri5:
        dopri5_.calc_state(t, out);
        return;
      case StepperKind::ros34pw2:
        rosenbrock_.calc_state(t, out);
        return;
      case StepperKind::dop853:
        dop853_.calc_state(system_, t, out);
        return;
      case StepperKind::rk4:
        rk4_.do_step(system_, x_prev_, t_prev_, out, t - t_prev_);
        return;
    }
  }

  /// Whether ROS34PW2 would accept a step of `factor` × the current step from the current state
  /// (the LSODA idea: switch to the stiff method where it steps further).
  bool stiff_step_accepted(double factor) {
    const double h = factor * std::max(dt_, t_ - t_prev_);
    return rosenbrock_.trial(system_, x_, t_, h, end_derivative()) <= 1.0;
  }

  /// A first step from (t, x) whose local error is about a hundredth of the tolerance: Hairer,
  /// Nørsett & Wanner, Solving ODEs I (2nd ed., 1993), §II.4, "Starting step size". Costs two
  /// evaluations, one where f(t0, x0) is given as `f_known`; `f0` receives it. NOTE: after a jump
  /// in the forces (a parachute opening: 14 g) it gives 10 ms where a fixed first step would
  /// either waste steps growing from 1 ms or overshoot.
  double starting_step(const State& x0, double t0, const State* f_known, State& f0) {
    const int order = kind_ == StepperKind::ros34pw2 ? 3 : (kind_ == StepperKind::dop853 ? 8 : 5);
    State x1, f1;
    if (f_known)
      f0 = *f_known;
    else
      evaluate_at_step_end(system_, x0, f0, t0);
    double d0 = 0.0, d1 = 0.0;
    for (std::size_t i = 0; i < x0.size(); ++i) {
      const double sc =
          settings_.absolute_tolerance + settings_.relative_tolerance * std::abs(x0[i]);
      d0 += (x0[i] / sc) * (x0[i] / sc);
      d1 += (f0[i] / sc) * (f0[i] / sc);
    }
    d0 = std::sqrt(d0 / static_cast<double>(N));
    d1 = std::sqrt(d1 / static_cast<double>(N));
    const double h0 = (d0 < 1e-5 || d1 < 1e-5) ? 1e-6 : 0.01 * d0 / d1;
    for (std::size_t i = 0; i < x0.size(); ++i) x1[i] = x0[i] + h0 * f0[i];
    system_(x1, f1, t0 + h0);
    double d2 = 0.0;
    for (std::size_t i = 0; i < x0.size(); ++i) {
      const double sc =
          settings_.absolute_tolerance + settings_.relative_tolerance * std::abs(x0[i]);
      d2 += ((f1[i] - f0[i]) / sc) * ((f1[i] - f0[i]) / sc);
    }
    d2 = std::sqrt(d2 / static_cast<double>(N)) / h0;
    const double dmax = std::max(d1, d2);
    const double h1 =
        dmax <= 1e-15 ? std::max(1e-6, h0 * 1e-3) : std::pow(0.01 / dmax, 1.0 / (order + 1));
    return std::min(100.0 * h0, h1);
  }

  double previous_time() const { return t_prev_; }
  double current_time() const { return t_; }
  /// f at the current end point where the stepper holds it (DOPRI5's and DOP853's last stage,
  /// ROS34PW2's end evaluation), else nullptr.
  const State* end_derivative() const {
    if (kind_ == StepperKind::dopri5) return &dopri5_.current_derivative();
    if (kind_ == StepperKind::dop853) return &dop853_.current_derivative();
    if (kind_ == StepperKind::ros34pw2) return &rosenbrock_.current_derivative();
    return nullptr;
  }
  const State& current_state() const { return x_; }
  long steps() const { return steps_; }
  long rejected_steps() const { return rejected_; }

 private:
  /// One accepted step of an adaptive stepper of this folder, which it then reports.
  template <class Stepper>
  void adaptive_step(Stepper& stepper, double t_limit) {
    rejected_ += stepper.do_step(system_, t_limit);
    t_ = stepper.current_time();
    x_ = stepper.current_state();
    dt_ = stepper.current_time_step();
    ++steps_;
  }

  IntegratorSettings settings_;
  System system_{};
  DormandPrince5<N> dopri5_;
  Dop853<N> dop853_;
  boost::numeric::odeint::runge_kutta4<State> rk4_;
  RosenbrockW34<N> rosenbrock_;
  StepperKind kind_;
  double t_prev_ = 0.0, t_ = 0.0, dt_ = 0.0;
  State x_prev_{}, x_{};
  long steps_ = 0, rejected_ = 0;
  bool started_ = false;
};

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

}  // namespace ascent
