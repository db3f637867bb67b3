// Cost of one call of each environment model and of a table look-up (the pieces of a
// right-hand-side evaluation).
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "ascent/environment/atmosphere.hpp"
#include "ascent/environment/frames.hpp"
#include "ascent/environment/gravitation.hpp"
#include "ascent/io/csv.hpp"
#include "ascent/math/interpolation.hpp"

using namespace ascent;

namespace {

// Heights swept from `low` to `high` (m) in steps that do not divide the layers evenly. Above
// 86 km US 1976 interpolates its species' diffusion, tabulated at first use.
template <class Model>
void atmosphere(benchmark::State& state, Model model, double low, double high, double step) {
  double h = low;
  for (auto _ : state) {
    h = h > high ? low : h + step;
    benchmark::DoNotOptimize(model.at(h));
  }
}

void gravitation(benchmark::State& state, Planet planet, GravitationKind kind) {
  const Gravitation g(planet, kind);
  Vec3 r(6.4e6, 1e5, 2e6);
  for (auto _ : state) {
    r.z() += 1.0;
    benchmark::DoNotOptimize(g.acceleration(r));
  }
}

void geodetic_height(benchmark::State& state, Planet planet) {
  const Geodesy geo(planet);
  Vec3 r(5.2e6, -3.1e6, 2.4e6);
  for (auto _ : state) {
    r.z() += 1.0;
    benchmark::DoNotOptimize(geo.height(r));
  }
}

// NOTE: the *_latency variants feed each result into the next input, as a right-hand side does
// (the height comes from the geodesy, the Mach number from the atmosphere): they time one call's
// dependency chain, where the plain variants let consecutive calls overlap.
template <class Model>
void atmosphere_latency(benchmark::State& state, Model model) {
  double h = 0.0;
  for (auto _ : state) {
    const AtmosphereState s = model.at(h);
    h = (h > 90e3 ? 0.0 : h + 137.0) + 1e-300 * s.pressure_Pa;
  }
  benchmark::DoNotOptimize(h);
}

void geodetic_height_latency(benchmark::State& state, Planet planet) {
  const Geodesy geo(planet);
  Vec3 r(5.2e6, -3.1e6, 2.4e6);
  for (auto _ : state) r.z() += 1.0 + 1e-300 * geo.height(r);
  benchmark::DoNotOptimize(r);
}

// Calisto's drag curve (RocketPy's, 200 rows every 0.01 in Mach) at a Mach number sweeping 0 to
// 2.2 and back, as during a flight.
void drag_curve(benchmark::State& state) {
  const io::NumericTable d =
      io::read_numeric_csv(std::string(ASCENT_EXAMPLES_DIR) + "/data/calisto_drag_curve.csv",
                           {"mach", "cd"}, io::HeaderMode::optional);
  const LinearTable cd(d.column(std::size_t{0}), d.column(std::size_t{1}));
  double mach = 0.0, step = 0.0013;
  for (auto _ : state) {
    mach += step;
    if (mach > 2.2 || mach < 0.0) step = -step;
    benchmark::DoNotOptimize(cd(mach));
  }
}

}  // namespace

BENCHMARK_CAPTURE(atmosphere, us76, Us1976Atmosphere{}, 0.0, 90e3, 137.0);
BENCHMARK_CAPTURE(atmosphere_latency, us76, Us1976Atmosphere{});
BENCHMARK_CAPTURE(atmosphere, us76_above_86km, Us1976Atmosphere{}, 86e3, 990e3, 1370.0);
BENCHMARK_CAPTURE(atmosphere, exponential, ExponentialAtmosphere{}, 0.0, 90e3, 137.0);
BENCHMARK_CAPTURE(atmosphere, vacuum, VacuumAtmosphere{}, 0.0, 90e3, 137.0);
BENCHMARK_CAPTURE(gravitation, uniform_flat, flat_earth(), GravitationKind::uniform);
BENCHMARK_CAPTURE(gravitation, inverse_square, earth_wgs84(), GravitationKind::inverse_square);
BENCHMARK_CAPTURE(gravitation, zonal_j2, earth_wgs84(), GravitationKind::zonal);
BENCHMARK_CAPTURE(gravitation, zonal_j4, earth_wgs84_j4(), GravitationKind::zonal);
BENCHMARK_CAPTURE(geodetic_height, wgs84, earth_wgs84());
BENCHMARK_CAPTURE(geodetic_height, sphere, spherical_earth());
BENCHMARK_CAPTURE(geodetic_height_latency, wgs84, earth_wgs84());
BENCHMARK(drag_curve);
