// The finite-difference step of targeting (targeting/solver.hpp) against the flight's integration
// noise: the derivative of the orbital launcher's apoapsis height with respect to the kick's end,
// at the targeted solution, by forward differences of step h = k · max(|p|, max − min), for the
// trials' integration tolerance ε = 1e-7 (a run's) and 1e-10 (targeting's default), against a
// reference by central differences at ε = 1e-12. Prints a Markdown table for docs/guidance.md.
#include <cmath>
#include <cstdio>
#include <vector>

#include "ascent/io/mission_file.hpp"
#include "ascent/simulation/simulation.hpp"
#include "ascent/targeting/mission_targeting.hpp"

using namespace ascent;

int main() {
  using Document = io::MissionDocument;
  const Document document(std::string(ASCENT_EXAMPLES_DIR) + "/orbital_launcher_target.toml",
                          Document::Parameters::targeting);
  const targeting::MissionSolution s = targeting::solve_mission(document, false);
  const double p = s.solution.parameters[0];
  const targeting::Parameter& q = document.targeting()->parameters[0];
  const double scale = std::max(std::abs(p), q.max - q.min);
  const auto apoapsis = [&](double value, double tolerance) {
    const MissionSettings m = targeting::trial_mission(document.read({value}), tolerance);
    const FlightResult r = simulate(m);
    return r.summary.orbit_apoapsis_height_m;
  };
  const double h_ref = std::cbrt(1e-12) * scale;
  const double reference =
      (apoapsis(p + h_ref, 1e-12) - apoapsis(p - h_ref, 1e-12)) / (2.0 * h_ref);
  std::printf(
      "kick end p = %.9f deg; reference d(apoapsis)/dp = %.6e m/deg (central, eps 1e-12)\n\n", p,
      reference);
  std::printf(
      "| trial tolerance eps | step k = h / max(|p|, max - min) | d(apoapsis)/dp [m/deg] | "
      "relative error |\n|---|---|---|---|\n");
  for (const double eps : {1e-7, 1e-10}) {
    const double base = apoapsis(p, eps);
    for (const double k : {1e-11, 1e-9, 1e-7, std::sqrt(eps), 1e-3, 1e-2}) {
      const double h = k * scale;
      const double d = (apoapsis(p + h, eps) - base) / h;
      std::printf("| %.0e | %.2e%s | %.6e | %.2e |\n", eps, k,
                  std::abs(k - std::sqrt(eps)) < 1e-15 ? " (sqrt(eps), the rule)" : "", d,
                  std::abs(d - reference) / std::abs(reference));
    }
  }
  return 0;
}
