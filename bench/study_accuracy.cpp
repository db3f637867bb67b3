// Accuracy for cost: for each stepper and tolerance, the right-hand-side evaluations a flight needs
// and its error against a reference flown at tolerance 1e-13 (Dormand–Prince). Prints the table of
// docs/performance.md. Run: build-bench/bench/ascent_study_accuracy [EXAMPLES_DIR]
#include <cstdio>
#include <string>

#include "ascent/io/mission_file.hpp"
#include "ascent/simulation/simulation.hpp"
#include "support/missions.hpp"

using namespace ascent;

namespace {

struct Case {
  const char* file;
  bool orbital;
};

void study(const std::string& dir, const Case& c) {
  MissionSettings base = io::read_mission(dir + "/" + c.file);
  base.output.interval_s = 0.0;
  MissionSettings ref_settings = base;
  ref_settings.integrator.stepper = StepperKind::dopri5;
  ref_settings.integrator.parachute_stepper = StepperKind::dopri5;
  test_missions::set_tolerances_everywhere(ref_settings.integrator, 1e-13);
  const FlightResult ref = simulate(ref_settings);
  std::printf("\n%s (reference: dopri5 at 1e-13, %ld evaluations)\n", c.file,
              ref.statistics.rhs_evaluations);
  if (c.orbital)
    std::printf(
        "| stepper | tolerance | evaluations | semi-major axis error [m] | insertion time error "
        "[s] |\n|---|---|---|---|---|\n");
  else
    std::printf(
        "| stepper | tolerance | evaluations | apogee height error [m] | apogee time error [s] | "
        "impact point error [m] |\n|---|---|---|---|---|---|\n");
  struct Scheme {
    const char* name;
    StepperKind stepper, parachute_stepper;
  };
  const Scheme schemes[] = {
      {"dopri5, ros34pw2 under parachutes", StepperKind::dopri5, StepperKind::ros34pw2},
      {"dopri5", StepperKind::dopri5, StepperKind::dopri5},
      {"dop853", StepperKind::dop853, StepperKind::dop853},
  };
  for (const Scheme& scheme : schemes) {
    if (c.orbital && scheme.parachute_stepper != scheme.stepper) continue;  // no parachutes
    for (double tol : {1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11}) {
      MissionSettings m = base;
      m.integrator.stepper = scheme.stepper;
      m.integrator.parachute_stepper = scheme.parachute_stepper;
      test_missions::set_tolerances_everywhere(m.integrator, tol);
      const FlightResult r = simulate(m);
      const char* name = scheme.name;
      if (c.orbital) {
        std::printf("| %s | %.0e | %ld | %.3e | %.3e |\n", name, tol, r.statistics.rhs_evaluations,
                    r.summary.orbit->semi_major_axis_m - ref.summary.orbit->semi_major_axis_m,
                    r.summary.final_time_s - ref.summary.final_time_s);
      } else {
        std::printf("| %s | %.0e | %ld | %.3e | %.3e | %.3e |\n", name, tol,
                    r.statistics.rhs_evaluations,
                    r.summary.apogee->height_m - ref.summary.apogee->height_m,
                    r.summary.apogee->time_s - ref.summary.apogee->time_s,
                    (r.summary.impact->r_pcpf_m - ref.summary.impact->r_pcpf_m).norm());
      }
    }
  }
  if (c.orbital) return;
  // The tolerance under parachutes alone, the default one elsewhere.
  std::printf(
      "\n| parachute tolerance | evaluations | apogee height error [m] | impact point error [m] "
      "| impact time error [s] | impact speed error [m/s] |\n|---|---|---|---|---|---|\n");
  for (double tol : {1e-7, 1e-6, 1e-5, 1e-4, 3e-4, 1e-3, 3e-3, 1e-2}) {
    MissionSettings m = base;
    m.integrator.parachute_relative_tolerance = m.integrator.parachute_absolute_tolerance = tol;
    const FlightResult r = simulate(m);
    std::printf("| %.0e | %ld | %.3e | %.3e | %.3e | %.3e |\n", tol, r.statistics.rhs_evaluations,
                r.summary.apogee->height_m - ref.summary.apogee->height_m,
                (r.summary.impact->r_pcpf_m - ref.summary.impact->r_pcpf_m).norm(),
                r.summary.impact->time_s - ref.summary.impact->time_s,
                r.summary.impact->speed_m_s - ref.summary.impact->speed_m_s);
  }
}

}  // namespace

int main(int argc, char** argv) {
  const std::string dir = argc > 1 ? argv[1] : ASCENT_EXAMPLES_DIR;
  study(dir, {"calisto.toml", false});
  study(dir, {"two_stage_sounding_rocket.toml", false});
  study(dir, {"orbital_launcher.toml", true});
  return 0;
}
