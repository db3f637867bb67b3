// Dormand–Prince 5(4) with its 4th-order dense output, controlled, on a fixed-size state.
//
// References: J. R. Dormand and P. J. Prince, "A family of embedded Runge–Kutta formulae",
// J. Comput. Appl. Math. 6 (1980) 19–26 (the tableau, FSAL); L. F. Shampine, "Some practical
// Runge–Kutta formulas", Math. Comp. 46 (1986) 135–150 (the dense output); Hairer, Nørsett &
// Wanner, Solving ODEs I (2nd ed.), §II.5 and §II.6.
//
// Error control as Boost.Odeint's controlled_runge_kutta, which flew every flight before and whose
// accuracy-for-cost study chose the defaults: per component |err| ≤ abs + rel (|x| + h |ẋ|), the
// largest ratio e decides; rejected: h × max(0.9 e^(−1/3), 0.2); accepted with e < 0.5:
// h × 0.9 max(e, 5⁻⁵)^(−1/5), else h kept; kept too after a rejection in the same step (Hairer,
// Nørsett & Wanner §II.4); never above the largest step.
// NOTE: written out rather than taken from Odeint because its generic machinery (resizers, the
// algebra over seven-element arrays, the dense-output wrapper's state copies) cost about 2 400
// instructions a step beyond the evaluations, 13% of a Calisto flight; a landing on a limit also
// re-evaluated the derivative there, which FSAL already holds.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "ascent/integration/step_control.hpp"

namespace ascent {

// NOTE: the first stage k₁ is the step start's derivative f₀ and, by FSAL, the last stage k₇ is the
// step end's f₁: they are StepEnds' f0_ and f1_.
template <std::size_t N>
class DormandPrince5 : public StepEnds<N> {
  using Base = StepEnds<N>;
  using Base::control_, Base::dt_, Base::f0_, Base::f1_, Base::t0_, Base::t1_, Base::x0_, Base::x1_;

 public:
  using Vector = std::array<double, N>;
  using Settings = StepControlSettings;

  explicit DormandPrince5(const Settings& s) : Base(s) {}

  /// One accepted step, of at most t_limit − current_time() (> 0). Returns the rejected tries.
  template <class System>
  int do_step(System& system, double t_limit) {
    return this->controlled_step(
        "dopri5", t_limit, [&](double h, double t_end) { return attempt(system, h, t_end); },
        [](double e, double h, int rejected) {
          // NOTE: not longer right after a rejection (as Hairer & Wanner's DOPRI5 code, and
          // ROS34PW2 here): across the drag table's kinks the grown step failed again (Calisto's
          // coast: 9 rejections → 4; 641 → 617 evaluations, docs/performance.md).
          if (e < 0.5 && rejected == 0)
            return h * 0.9 * std::pow(std::max(e, kMinError), -1.0 / 5.0);
          return h;
        },
        [](double e, double h) {
          return h * std::max(std::isfinite(e) ? 0.9 * std::pow(e, -1.0 / 3.0) : 0.0, 0.2);
        });
  }

  /// The state at t in [previous_time(), current_time()], 4th order (Shampine's interpolant).
  void calc_state(double t, Vector& out) const {
    const double h = t1_ - t0_;
    if (!(h > 0.0)) {
      out = x1_;
      return;
    }
    const double theta = (t - t0_) / h;
    const double X1 = 5.0 * (2558722523.0 - 31403016.0 * theta) / 11282082432.0;
    const double X3 = 100.0 * (882725551.0 - 15701508.0 * theta) / 32700410799.0;
    const double X4 = 25.0 * (443332067.0 - 31403016.0 * theta) / 1880347072.0;
    const double X5 = 32805.0 * (23143187.0 - 3489224.0 * theta) / 199316789632.0;
    const double X6 = 55.0 * (29972135.0 - 7076736.0 * theta) / 822651844.0;
    const double X7 = 10.0 * (7414447.0 - 829305.0 * theta) / 29380423.0;
    const double tm1 = theta - 1.0, th2 = theta * theta;
    const double A = th2 * (3.0 - 2.0 * theta), B = th2 * tm1, C = th2 * tm1 * tm1,
                 D = theta * tm1 * tm1;
    const double w1 = h * (A * kB1 - C * X1 + D), w3 = h * (A * kB3 + C * X3),
                 w4 = h * (A * kB4 - C * X4), w5 = h * (A * kB5 + C * X5),
                 w6 = h * (A * kB6 - C * X6), w7 = h * (B + C * X7);
    for (std::size_t i = 0; i < N; ++i)
      out[i] = x0_[i] + w1 * f0_[i] + w3 * k3_[i] + w4 * k4_[i] + w5 * k5_[i] + w6 * k6_[i] +
               w7 * f1_[i];
  }

 private:
  static constexpr double kA21 = 1.0 / 5.0;
  static constexpr double kA31 = 3.0 / 40.0, kA32 = 9.0 / 40.0;
  static constexpr double kA41 = 44.0 / 45.0, kA42 = -56.0 / 15.0, kA43 = 32.0 / 9.0;
  static constexpr double kA51 = 19372.0 / 6561.0, kA52 = -25360.0 / 2187.0,
                          kA53 = 64448.0 / 6561.0, kA54 = -212.0 / 729.0;
  static constexpr double kA61 = 9017.0 / 3168.0, kA62 = -355.0 / 33.0, kA63 = 46732.0 / 5247.0,
                          kA64 = 49.0 / 176.0, kA65 = -5103.0 / 18656.0;
  static constexpr double kB1 = 35.0 / 384.0, kB3 = 500.0 / 1113.0, kB4 = 125.0 / 192.0,
                          kB5 = -2187.0 / 6784.0, kB6 = 11.0 / 84.0;
  // b − b̂ (the 4th-order solution's weights: 5179/57600, 7571/16695, 393/640, −92097/339200,
  // 187/2100, 1/40).
  static constexpr double kE1 = kB1 - 5179.0 / 57600.0, kE3 = kB3 - 7571.0 / 16695.0,
                          kE4 = kB4 - 393.0 / 640.0, kE5 = kB5 + 92097.0 / 339200.0,
                          kE6 = kB6 - 187.0 / 2100.0, kE7 = -1.0 / 40.0;
  static constexpr double kMinError = 1.0 / 3125.0;  // 5⁻⁵: growth at most 5 × 0.9

  // One step of h from (t0, x0, k1): fills x1, k2…k7 and returns the error ratio.
  template <class System>
  double attempt(System& system, double h, double t_end) {
    Vector y;
    for (std::size_t i = 0; i < N; ++i) y[i] = x0_[i] + h * kA21 * f0_[i];
    system(y, k2_, t0_ + h / 5.0);
    for (std::size_t i = 0; i < N; ++i) y[i] = x0_[i] + h * (kA31 * f0_[i] + kA32 * k2_[i]);
    system(y, k3_, t0_ + h * 0.3);
    for (std::size_t i = 0; i < N; ++i)
      y[i] = x0_[i] + h * (kA41 * f0_[i] + kA42 * k2_[i] + kA43 * k3_[i]);
    system(y, k4_, t0_ + h * 0.8);
    for (std::size_t i = 0; i < N; ++i)
      y[i] = x0_[i] + h * (kA51 * f0_[i] + kA52 * k2_[i] + kA53 * k3_[i] + kA54 * k4_[i]);
    system(y, k5_, t0_ + h * (8.0 / 9.0));
    for (std::size_t i = 0; i < N; ++i)
      y[i] = x0_[i] +
             h * (kA61 * f0_[i] + kA62 * k2_[i] + kA63 * k3_[i] + kA64 * k4_[i] + kA65 * k5_[i]);
    system(y, k6_, t0_ + h);
    for (std::size_t i = 0; i < N; ++i)
      x1_[i] =
          x0_[i] + h * (kB1 * f0_[i] + kB3 * k3_[i] + kB4 * k4_[i] + kB5 * k5_[i] + kB6 * k6_[i]);
    // NOTE: at the time the step ends at, t_limit when it lands there (t₀ + h may round off it).
    evaluate_at_step_end(system, x1_, f1_, t_end);
    double worst = 0.0;
    for (std::size_t i = 0; i < N; ++i) {
      const double err = h * (kE1 * f0_[i] + kE3 * k3_[i] + kE4 * k4_[i] + kE5 * k5_[i] +
                              kE6 * k6_[i] + kE7 * f1_[i]);
      const double scale = control_.absolute_tolerance +
                           control_.relative_tolerance * (std::abs(x0_[i]) + h * std::abs(f0_[i]));
      worst = worse_error_ratio(worst, err, scale);
    }
    return worst;
  }

  Vector k2_{}, k3_{}, k4_{}, k5_{}, k6_{};
};

}  // namespace ascent
