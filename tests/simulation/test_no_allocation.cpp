// No heap allocation inside the integration loop: a counting global operator new shows that the
// number of allocations of a flight does not grow with its number of steps.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <new>

#include "ascent/simulation/simulation.hpp"

namespace {
std::atomic<long> g_allocations{0};
}

// NOTE: replacing the global allocation functions counts every allocation in this test binary; the
// counter is only read around simulate() calls below, so other tests are unaffected.
// NOTE: GCC 12 sees these replacements inlined next to a std::string's delete and reports
// malloc/free as mismatched with new/delete (-Wmismatched-new-delete): here they are the pair.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif
void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
// NOTE: every other form is replaced too, so that no allocation reaches the library's own
// operator new and then this file's delete (or the reverse): std::stable_sort's temporary buffer
// (write_ground_track_kml) takes the nothrow form, and AddressSanitizer reports the mismatch.
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  ++g_allocations;
  return std::malloc(n ? n : 1);
}
void* operator new[](std::size_t n, const std::nothrow_t& t) noexcept { return operator new(n, t); }
void* operator new(std::size_t n, std::align_val_t a) {
  ++g_allocations;
  const std::size_t alignment = std::max(static_cast<std::size_t>(a), sizeof(void*));
  const std::size_t size = (n + alignment - 1) / alignment * alignment;  // aligned_alloc's rule
  if (void* p = std::aligned_alloc(alignment, size ? size : alignment)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n, std::align_val_t a) { return operator new(n, a); }
void* operator new(std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
  try {
    return operator new(n, a);
  } catch (const std::bad_alloc&) {
    return nullptr;
  }
}
void* operator new[](std::size_t n, std::align_val_t a, const std::nothrow_t& t) noexcept {
  return operator new(n, a, t);
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept { std::free(p); }

using namespace ascent;

namespace {

MissionSettings orbit(double revolutions) {
  MissionSettings m;
  m.planet = earth_wgs84();
  m.gravitation = GravitationKind::zonal;
  m.atmosphere = Atmosphere(Us1976Atmosphere{});
  FreeStart f;
  f.inertial = true;
  f.r_icp_m = Vec3(6778e3, 0, 0);
  f.v_icp_m_s = Vec3(0, 7668.0 * std::cos(0.9), 7668.0 * std::sin(0.9));
  m.free_start = f;
  StageSettings s;
  s.structure_mass_kg = 500.0;
  s.aerodynamics.reference_area_m2 = 1.0;
  s.aerodynamics.cd_power_off = LinearTable({0.0}, {2.2});
  m.vehicle.stages.push_back(s);
  m.end.max_time_s = revolutions * 5560.0;
  m.output.interval_s = 0.0;  // summary and events only
  return m;
}

// A body falling under an open parachute from `height_m`: the descent settles and goes on with
// the stiff stepper (ROS34PW2), whose steps the count must cover too.
MissionSettings parachute_descent(double height_m) {
  MissionSettings m;
  m.planet = earth_wgs84();
  m.gravitation = GravitationKind::zonal;
  m.atmosphere = Atmosphere(Us1976Atmosphere{});
  FreeStart f;
  f.position = {0.6, -1.9, height_m};
  f.v_rel_ned_m_s = Vec3(5.0, 0.0, 20.0);
  m.free_start = f;
  StageSettings s;
  s.structure_mass_kg = 20.0;
  s.aerodynamics.reference_area_m2 = 0.02;
  s.aerodynamics.cd_power_off = LinearTable({0.0}, {0.5});
  m.vehicle.stages.push_back(s);
  ParachuteSettings chute;
  chute.cd_area_m2 = 8.0;
  chute.trigger = Trigger::at_time(0.5);
  m.vehicle.parachutes.push_back(chute);
  m.end.max_time_s = 1e5;
  m.output.interval_s = 0.0;
  return m;
}

long allocations_of(const MissionSettings& m, long& steps) {
  const long before = g_allocations.load();
  const FlightResult r = simulate(m);
  steps = r.statistics.steps;
  return g_allocations.load() - before;
}

// Flies `warm_up`, then `short_flight` and `long_flight`, and expects the long one to take at
// least `step_ratio` times the short one's steps with the same allocations. Returns the long
// flight's steps.
// NOTE: the warm-up pays the process's one-time set-ups (the US 1976 upper-atmosphere tables are
// built on their first query above 86 km); they are not part of any integration loop.
long expect_allocations_independent_of_steps(const MissionSettings& warm_up,
                                             const MissionSettings& short_flight,
                                             const MissionSettings& long_flight, long step_ratio) {
  long steps_short = 0, steps_long = 0;
  allocations_of(warm_up, steps_short);
  const long allocations_short = allocations_of(short_flight, steps_short);
  const long allocations_long = allocations_of(long_flight, steps_long);
  EXPECT_GT(steps_long, step_ratio * steps_short);
  EXPECT_EQ(allocations_long, allocations_short) << "steps " << steps_short << " vs " << steps_long;
  return steps_long;
}

}  // namespace

TEST(NoAllocation, AllocationsDoNotGrowWithTheNumberOfSteps) {
  expect_allocations_independent_of_steps(orbit(0.1), orbit(1.0), orbit(8.0), 5);
}

TEST(NoAllocation, TheStiffParachuteStepperAllocatesNothingEither) {
  const long steps_long = expect_allocations_independent_of_steps(
      parachute_descent(3000.0), parachute_descent(3000.0), parachute_descent(30000.0), 2);
  // The stiff stepper did fly the descent: DOPRI5 alone needs several times the steps.
  MissionSettings explicit_only = parachute_descent(30000.0);
  explicit_only.integrator.parachute_stepper = explicit_only.integrator.stepper;
  EXPECT_GT(simulate(explicit_only).statistics.steps, 3 * steps_long);
}
