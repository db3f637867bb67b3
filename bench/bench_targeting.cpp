// Targeting's cost in flights' time: `ascent target examples/orbital_launcher_target.toml` (the
// kick's end solved for a 250 x 500 km orbit) against one of its trial flights, both timed in the
// same run, so that the ratio does not depend on the machine's speed at the moment. The issue's
// criterion: at most 100 flights' time. Counters: flights and iterations per solve, and
// solve_over_flight, the solve's time over one trial flight's (the start point's, at the trials'
// integration tolerance).
#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>

#include "ascent/io/mission_file.hpp"
#include "ascent/simulation/simulation.hpp"
#include "ascent/targeting/mission_targeting.hpp"

using namespace ascent;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void targeting_orbital_launcher(benchmark::State& state) {
  using Document = io::MissionDocument;
  const Document document(std::string(ASCENT_EXAMPLES_DIR) + "/orbital_launcher_target.toml",
                          Document::Parameters::targeting);
  const targeting::TargetingSettings& settings = *document.targeting();
  std::vector<double> start;
  for (const auto& p : settings.parameters) start.push_back(p.start);
  const MissionSettings trial =
      targeting::trial_mission(document.read(start), settings.relative_tolerance);
  double solve_s = 0.0, flight_s = 0.0;
  long solves = 0, flights = 0;
  int evaluations = 0, iterations = 0;
  for (auto _ : state) {
    auto t0 = std::chrono::steady_clock::now();
    const targeting::MissionSolution s = targeting::solve_mission(document, false);
    solve_s += seconds_since(t0);
    ++solves;
    evaluations = s.solution.evaluations;
    iterations = s.solution.iterations;
    // One trial flight after each solve: the two interleaved, as the machine's speed drifts.
    t0 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(simulate(trial));
    flight_s += seconds_since(t0);
    ++flights;
  }
  state.counters["flights"] = evaluations;
  state.counters["iterations"] = iterations;
  state.counters["flight_ms"] = 1e3 * flight_s / static_cast<double>(flights);
  state.counters["solve_over_flight"] =
      (solve_s / static_cast<double>(solves)) / (flight_s / static_cast<double>(flights));
}
BENCHMARK(targeting_orbital_launcher)->Unit(benchmark::kMillisecond);

}  // namespace
