// What the adaptive steppers of this folder (dormand_prince.hpp, rosenbrock_w.hpp) share in their
// step-size control: the error norm's per-component update and the step-underflow check.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "ascent/math/types.hpp"

namespace ascent {

/// The larger of `worst` and |err| / scale, the error norm's update for one component; a NaN
/// ratio (a state the models cannot evaluate) counts as infinitely bad, so the step is rejected.
inline double worse_error_ratio(double worst, double err, double scale) {
  const double r = std::abs(err) / scale;
  if (r <= worst) return worst;
  return std::isnan(r) ? std::numeric_limits<double>::infinity() : r;
}

/// f(t, x) at the state a step would end at: through the system's step_end(x, dxdt, t) where it
/// has one (which may keep what it computes there for the step's end point), else its operator().
template <class System, class Vector>
void evaluate_at_step_end(System& system, const Vector& x, Vector& dxdt, double t) {
  if constexpr (requires { system.step_end(x, dxdt, t); })
    system.step_end(x, dxdt, t);
  else
    system(x, dxdt, t);
}

/// Throws DomainError when a step keeps failing: more than `max_rejected` tries, or a step no
/// longer distinguishable from the time t (s) it starts at. `stepper` names it in the message.
inline void require_step_possible(const char* stepper, int rejected, int max_rejected, double h,
                                  double t) {
  if (rejected > max_rejected || !(h > 1e-14 * std::max(1.0, std::abs(t))))
    throw DomainError(std::string(stepper) + ": step size underflow at t = " + std::to_string(t) +
                      " s");
}

}  // namespace ascent
