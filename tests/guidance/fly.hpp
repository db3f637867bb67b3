// The guidance tests' integration: a small System flown with the project's Dormand–Prince 5(4)
// (include/ascent/integration/dormand_prince.hpp) from t0 to exactly t1.
#pragma once

#include <array>

#include "ascent/integration/dormand_prince.hpp"

namespace ascent::test_guidance {

/// The state at t1 of ẋ = f(x, t) from (t0, x0), controlled at `tolerance` (absolute and
/// relative); the last step lands on t1.
template <std::size_t N, class System>
std::array<double, N> fly(System& f, const std::array<double, N>& x0, double t0, double t1,
                          double tolerance) {
  if (!(t1 > t0)) return x0;
  typename DormandPrince5<N>::Settings s;
  s.absolute_tolerance = s.relative_tolerance = tolerance;
  DormandPrince5<N> stepper(s);
  stepper.initialize(f, x0, t0, std::min(1e-2, t1 - t0));
  while (stepper.current_time() < t1) stepper.do_step(f, t1);
  return stepper.current_state();
}

}  // namespace ascent::test_guidance
