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

/// Throws DomainError when a step keeps failing: more than `max_rejected` tries, or a step no
/// longer distinguishable from the time t (s) it starts at. `stepper` names it in the message.
inline void require_step_possible(const char* stepper, int rejected, int max_rejected, double h,
                                  double t) {
  if (rejected > max_rejected || !(h > 1e-14 * std::max(1.0, std::abs(t))))
    throw DomainError(std::string(stepper) + ": step size underflow at t = " + std::to_string(t) +
                      " s");
}

}  // namespace ascent
