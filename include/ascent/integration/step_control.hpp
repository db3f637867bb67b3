// What the adaptive steppers of this folder (dormand_prince.hpp, dop853.hpp, rosenbrock_w.hpp)
// share: the state they carry from step to step (the last step's ends with their derivatives, the
// next step, the tolerances), the explicit ones' loop of tries until a step passes and, in their
// step-size control, the error norm's per-component update, the step-underflow check and the
// evaluation at a step's end.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>

#include "ascent/math/types.hpp"

namespace ascent {

/// The error control of an adaptive stepper: per component |err| ≤ absolute + relative × (a
/// magnitude of the state, the stepper's), and the largest step (in the units of t).
struct StepControlSettings {
  double absolute_tolerance = 1e-8;
  double relative_tolerance = 1e-8;
  double max_step = std::numeric_limits<double>::infinity();
};

/// f(t, x) at the state a step would end at: through the system's step_end(x, dxdt, t) where it
/// has one (which may keep what it computes there for the step's end point), else its operator().
template <class System, class Vector>
void evaluate_at_step_end(System& system, const Vector& x, Vector& dxdt, double t) {
  if constexpr (requires { system.step_end(x, dxdt, t); })
    system.step_end(x, dxdt, t);
  else
    system(x, dxdt, t);
}

/// The larger of `worst` and |err| / scale, the error norm's update for one component; a NaN
/// ratio (a state the models cannot evaluate) counts as infinitely bad, so the step is rejected.
inline double worse_error_ratio(double worst, double err, double scale) {
  const double r = std::abs(err) / scale;
  if (r <= worst) return worst;
  return std::isnan(r) ? std::numeric_limits<double>::infinity() : r;
}

/// Throws DomainError when a step keeps failing: more than `max_rejected` tries, or a step no
/// longer distinguishable from the time t (s) it starts at. `stepper` names it in the message.
inline void require_step_possible(const char* stepper, int rejected, int max_rejected, double h,
                                  double t) {
  if (rejected > max_rejected || !(h > 1e-14 * std::max(1.0, std::abs(t))))
    throw DomainError(std::string(stepper) + ": step size underflow at t = " + std::to_string(t) +
                      " s");
}

/// The ends of the last step, (t₀, x₀, f₀) and (t₁, x₁, f₁) with f = ẋ, and the next step's length,
/// of a one-step method with a derivative at both ends (DOPRI5's and DOP853's first and FSAL
/// stages, ROS34PW2's Hermite data).
template <std::size_t N>
class StepEnds {
 public:
  using Vector = std::array<double, N>;

  /// Starts at (t, x) with a first step dt; evaluates f(t, x) unless given as `f`.
  template <class System>
  void initialize(System& system, const Vector& x, double t, double dt, const Vector* f = nullptr) {
    start(system, x, t, dt, f);
  }

  /// Changes the error tolerances from the next step on.
  void set_tolerances(double absolute, double relative) {
    control_.absolute_tolerance = absolute;
    control_.relative_tolerance = relative;
  }

  /// Goes on from the current end point with a first step dt, keeping its derivative: for a
  /// restart at a kink (f continuous there), where f(t, x) would be evaluated again to the bit.
  void continue_at_kink(double dt) {
    begin_step();
    dt_ = std::min(dt, control_.max_step);
  }

  double current_time() const { return t1_; }
  double previous_time() const { return t0_; }
  const Vector& current_state() const { return x1_; }
  /// f at the current end point (t₁, x₁).
  const Vector& current_derivative() const { return f1_; }
  double current_time_step() const { return dt_; }

 protected:
  explicit StepEnds(const StepControlSettings& s) : control_(s) {}

  /// Both ends at (t, x), a first step dt, and f(t, x): `f` where the caller has it, else evaluated
  /// (as at a step's end: see evaluate_at_step_end).
  template <class System>
  void start(System& system, const Vector& x, double t, double dt, const Vector* f = nullptr) {
    t0_ = t1_ = t;
    x0_ = x1_ = x;
    if (f)
      f1_ = *f;
    else
      evaluate_at_step_end(system, x1_, f1_, t1_);
    f0_ = f1_;
    dt_ = std::min(dt, control_.max_step);
  }
  /// The last step's end becomes the next one's start.
  void begin_step() {
    t0_ = t1_;
    x0_ = x1_;
    f0_ = f1_;
  }

  /// One accepted step of an explicit method, of at most t_limit − current_time() (> 0), tried
  /// again until its error passes: `attempt(h, t_end)` takes a step of h that ends at t_end
  /// (t_limit when it lands there), fills x₁ and returns its error ratio e; `accepted(e, h,
  /// rejected)` and `shrunk(e, h)` give the next step after an accepted and a rejected try.
  /// Returns the rejected tries; throws (require_step_possible, naming `stepper`) on underflow.
  template <class Attempt, class Accepted, class Shrunk>
  int controlled_step(const char* stepper, double t_limit, Attempt&& attempt, Accepted&& accepted,
                      Shrunk&& shrunk) {
    begin_step();
    int rejected = 0;
    for (;;) {
      const double remaining = t_limit - t0_;
      const bool landing = dt_ >= remaining;
      const double h = landing ? remaining : dt_;
      const double t_end = landing ? t_limit : t0_ + h;
      const double e = attempt(h, t_end);
      if (e <= 1.0) {
        t1_ = t_end;
        dt_ = std::min(accepted(e, h, rejected), control_.max_step);
        return rejected;
      }
      require_step_possible(stepper, ++rejected, 500, h, t0_);
      dt_ = std::min(shrunk(e, h), control_.max_step);
    }
  }

  StepControlSettings control_;
  double t0_ = 0.0, t1_ = 0.0, dt_ = 0.0;
  Vector x0_{}, x1_{}, f0_{}, f1_{};
};

}  // namespace ascent
