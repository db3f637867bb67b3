// Powered Explicit Guidance (include/ascent/guidance/powered_explicit_guidance.hpp) flying upper
// stages in its own model (vacuum, inverse-square gravity, constant thrust and exhaust velocity):
// the orbit reached from dispersed start states against the target (issue 17 §5: within 100 m in
// both apsis heights and 0.001° in inclination from at least 100 dispersed states), the cut-off
// state against the target, a two-stage flight, the hold near cut-off and bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

#include "ascent/analytic/kepler.hpp"
#include "ascent/guidance/powered_explicit_guidance.hpp"
#include "ascent/guidance/throttle.hpp"
#include "fly.hpp"

using namespace ascent;
using ascent::test_guidance::fly;

namespace {

constexpr double kMu = 3.986004418e14;  // WGS 84, m³/s²
constexpr double kRe = 6378137.0;       // m

// r (m), v (m/s), m (kg), inertial; the thrust's velocity ∫ F/m dt (m/s), an accelerometer's.
using State8 = std::array<double, 8>;

// The vehicle's true flight: thrust k F along the guidance command, mass flow k F/c, the throttle
// k from the acceleration limit (1 without one).
struct UpperStageFlight {
  double thrust, exhaust_velocity, max_acceleration;
  const PegSolution* guidance;
  void operator()(const State8& s, State8& ds, double t) const {
    const Vec3 r(s[0], s[1], s[2]);
    const double rn = r.norm();
    const double F = thrust * acceleration_limit_throttle(thrust, s[6], 0.0,
                                                          max_acceleration / kStandardGravity, 0.0);
    const Vec3 a = -kMu / (rn * rn * rn) * r + F / s[6] * guidance->thrust_direction(t);
    ds = {s[3], s[4], s[5], a.x(), a.y(), a.z(), -F / exhaust_velocity, F / s[6]};
  }
};

struct TrueStage {
  double thrust_N, exhaust_velocity_m_s, ignition_mass_kg, burn_time_s;  // at full thrust
  double max_acceleration_m_s2 = std::numeric_limits<double>::infinity();
};

struct Insertion {
  bool converged_at_start = false;
  bool reached_cutoff = false;  // cut off by guidance, not by running out of stages
  int unconverged_updates = 0;
  Vec3 r, v;
  double cutoff_time_s = 0.0;
  int stages_used = 0;
};

// Flies the stages back to back from (r0, v0) at t = 0 with a 1 s guidance cycle; the stepper
// lands on every guidance time, every burnout and on the cut-off time t + t_go (held in the last
// seconds), where the flight ends. Guidance is told the stages' true thrust and mass unless
// `believed` is given (one stage, no limit): then it is told that stage's nominal figures and its
// τ = m/ṁ from the thrust's velocity sensed over the last cycle, exact for constant thrust:
// Δv = c ln(τ_prev/(τ_prev − Δt)), so τ_now = Δt / expm1(Δv/c).
Insertion fly_guided(const std::vector<TrueStage>& stages, const CutoffTarget& target,
                     const Vec3& r0, const Vec3& v0, const TrueStage* believed = nullptr) {
  constexpr double kCycle = 1.0, kTolerance = 1e-11;
  PegSettings settings;
  settings.mu_m3_s2 = kMu;
  Insertion out;
  std::size_t k = 0;
  State8 x{r0.x(), r0.y(), r0.z(), v0.x(), v0.y(), v0.z(), stages[0].ignition_mass_kg, 0.0};
  double t_sensed = 0.0, v_sensed = 0.0;  // at the last update
  // NOTE: a stage under an acceleration limit burns longer than burn_time_s; the cases that fly
  // one end at cut-off within it (asserted by reached_cutoff), so its burnout is not located.
  const auto burnout_after = [](const TrueStage& s) {
    return std::isinf(s.max_acceleration_m_s2) ? s.burn_time_s
                                               : std::numeric_limits<double>::infinity();
  };
  double t = 0.0, t_burnout = burnout_after(stages[0]);
  std::array<GuidedStage, kMaxGuidedStages> guided{};
  const auto update = [&](const PegSolution& previous) {
    std::size_t n = 0;
    for (std::size_t j = k; j < stages.size(); ++j, ++n) {
      const TrueStage& s = stages[j];
      // NOTE: the propellant left as seconds at full thrust: t_burnout − t without a limit.
      const double left =
          s.burn_time_s - (s.ignition_mass_kg - x[6]) * s.exhaust_velocity_m_s / s.thrust_N;
      guided[n] = {s.thrust_N, s.exhaust_velocity_m_s, j == k ? x[6] : s.ignition_mass_kg,
                   j == k ? left : s.burn_time_s, s.max_acceleration_m_s2};
    }
    if (believed) {
      const double c = believed->exhaust_velocity_m_s, mdot = believed->thrust_N / c;
      const double m = believed->ignition_mass_kg - mdot * t;
      const double tau =
          t > t_sensed ? (t - t_sensed) / std::expm1((x[7] - v_sensed) / c) : m / mdot;
      guided[0] = {c * m / tau, c, m, believed->burn_time_s - t};
      t_sensed = t;
      v_sensed = x[7];
    }
    return update_peg(settings, target, std::span<const GuidedStage>(guided.data(), n), t,
                      Vec3(x[0], x[1], x[2]), Vec3(x[3], x[4], x[5]), previous);
  };
  PegSolution g = update(PegSolution{});
  out.converged_at_start = g.converged;
  for (int cycles = 0; cycles < 10000; ++cycles) {
    const double t_cut = g.cutoff_time_s();
    const double t_end = std::min({t + kCycle, t_burnout, t_cut});
    UpperStageFlight f{stages[k].thrust_N, stages[k].exhaust_velocity_m_s,
                       stages[k].max_acceleration_m_s2, &g};
    x = fly<8>(f, x, t, t_end, kTolerance);
    t = t_end;
    if (t_end == t_cut) {
      out.reached_cutoff = true;
      break;
    }
    if (t_end == t_burnout) {
      if (++k == stages.size()) break;
      x[6] = stages[k].ignition_mass_kg;
      t_burnout = t + burnout_after(stages[k]);
    }
    g = update(g);
    if (!g.converged && !g.holding) ++out.unconverged_updates;
  }
  out.r = Vec3(x[0], x[1], x[2]);
  out.v = Vec3(x[3], x[4], x[5]);
  out.cutoff_time_s = t;
  out.stages_used = static_cast<int>(std::min(k + 1, stages.size()));
  return out;
}

// A start state at latitude 28.5° (the Cape), height h, speed V and flight-path angle γ, heading
// along the plane of inclination i through it, turned out of that plane by `yaw`.
void start_state(double h, double V, double gamma, double i, double yaw, Vec3& r, Vec3& v) {
  const double lat = 28.5 * kDegToRad;
  r = (kRe + h) * Vec3(std::cos(lat), 0.0, std::sin(lat));
  OrbitGoal goal;
  goal.periapsis_height_m = goal.apoapsis_height_m = 300e3;
  goal.inclination_rad = i;
  const Vec3 n = cutoff_target(goal, r, Vec3::UnitY()).plane_normal_icp;
  const Vec3 up = r.normalized(), downrange = n.cross(up).normalized();
  const Vec3 horizontal = std::cos(yaw) * downrange + std::sin(yaw) * n;
  v = V * (std::cos(gamma) * horizontal + std::sin(gamma) * up);
}

struct Errors {
  double periapsis_m = 0.0, apoapsis_m = 0.0, inclination_deg = 0.0;
};

Errors orbit_errors(const Insertion& ins, const OrbitGoal& goal) {
  const OrbitalElements o = elements_from_state(ins.r, ins.v, kMu);
  return {std::abs(o.periapsis_radius_m - kRe - goal.periapsis_height_m),
          std::abs(o.apoapsis_radius_m - kRe - goal.apoapsis_height_m),
          std::abs(o.inclination_rad - goal.inclination_rad) * kRadToDeg};
}

// The upper stage: 300 kN, Isp 345 s, 30 t at ignition with 26 t of propellant (6.8 km/s),
// lit at 100 km, 2.8 km/s and 20° of climb, as after a first stage's burnout.
const TrueStage kUpper{300e3, 345.0 * kStandardGravity, 30e3,
                       26e3 * 345.0 * kStandardGravity / 300e3};

// 200 start states (100 per orbit), each of speed, mass and thrust ±3 %, height ±5 km,
// flight-path angle ±1°, heading ±0.5° out of the target plane, uniform, from a fixed generator.
// Bounds: the issue's, 100 m in both apsis heights and 0.001° in inclination, every case.
void dispersed_insertions(const OrbitGoal& goal, const char* name, bool sensed = false) {
  std::mt19937_64 gen(17);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Errors worst;
  double worst_radius = 0.0, worst_speed = 0.0, worst_gamma = 0.0;
  for (int c = 0; c < 100; ++c) {
    Vec3 r0, v0;
    start_state(100e3 + 5e3 * u(gen), 2800.0 * (1.0 + 0.03 * u(gen)), (20.0 + u(gen)) * kDegToRad,
                goal.inclination_rad, 0.5 * u(gen) * kDegToRad, r0, v0);
    TrueStage stage = kUpper;
    stage.ignition_mass_kg *= 1.0 + 0.03 * u(gen);
    const double thrust_factor = 1.0 + 0.03 * u(gen);
    stage.thrust_N *= thrust_factor;
    stage.burn_time_s /= thrust_factor;  // the same propellant
    const CutoffTarget target = cutoff_target(goal, r0, v0);
    const Insertion ins = fly_guided({stage}, target, r0, v0, sensed ? &kUpper : nullptr);
    ASSERT_TRUE(ins.converged_at_start) << name << " case " << c;
    ASSERT_TRUE(ins.reached_cutoff) << name << " case " << c;
    EXPECT_EQ(ins.unconverged_updates, 0) << name << " case " << c;
    const Errors e = orbit_errors(ins, goal);
    EXPECT_LT(e.periapsis_m, 100.0) << name << " case " << c;
    EXPECT_LT(e.apoapsis_m, 100.0) << name << " case " << c;
    EXPECT_LT(e.inclination_deg, 1e-3) << name << " case " << c;
    worst.periapsis_m = std::max(worst.periapsis_m, e.periapsis_m);
    worst.apoapsis_m = std::max(worst.apoapsis_m, e.apoapsis_m);
    worst.inclination_deg = std::max(worst.inclination_deg, e.inclination_deg);
    // The cut-off state against the target's radius, speed and flight-path angle.
    const double rn = ins.r.norm(), vn = ins.v.norm();
    worst_radius = std::max(worst_radius, std::abs(rn - target.radius_m));
    worst_speed = std::max(worst_speed, std::abs(vn - target.speed_m_s));
    worst_gamma = std::max(worst_gamma, std::abs(std::asin(ins.r.dot(ins.v) / (rn * vn)) -
                                                 target.flight_path_angle_rad));
  }
  // NOTE: a cut-off radius within 100 m, speed within 0.05 m/s and flight-path angle within
  // 0.001° put both apsides within about 100 m; the apsis bounds above are the requirement.
  EXPECT_LT(worst_radius, 100.0);
  EXPECT_LT(worst_speed, 0.05);
  EXPECT_LT(worst_gamma * kRadToDeg, 1e-3);
  std::printf(
      "[ guidance ] %s, 100 dispersed: worst periapsis %.3g m, apoapsis %.3g m, inclination "
      "%.3g deg; cut-off radius %.3g m, speed %.3g m/s, flight-path angle %.3g deg\n",
      name, worst.periapsis_m, worst.apoapsis_m, worst.inclination_deg, worst_radius, worst_speed,
      worst_gamma * kRadToDeg);
}

OrbitGoal goal_of(double hp, double ha, double i_deg) {
  OrbitGoal g;
  g.periapsis_height_m = hp;
  g.apoapsis_height_m = ha;
  g.inclination_rad = i_deg * kDegToRad;
  g.reference_radius_m = kRe;
  g.mu_m3_s2 = kMu;
  return g;
}

// The upper stage at its nominal start, aimed at a 300 km circular orbit at 51.6°.
struct NominalStart {
  OrbitGoal goal = goal_of(300e3, 300e3, 51.6);
  Vec3 r0, v0;
  CutoffTarget target;
  GuidedStage stage{kUpper.thrust_N, kUpper.exhaust_velocity_m_s, kUpper.ignition_mass_kg,
                    kUpper.burn_time_s};
  NominalStart() {
    start_state(100e3, 2800.0, 20.0 * kDegToRad, goal.inclination_rad, 0.0, r0, v0);
    target = cutoff_target(goal, r0, v0);
  }
  PegSolution first_update(const PegSettings& settings) const {
    return update_peg(settings, target, std::span(&stage, 1), 0.0, r0, v0, {});
  }
};

}  // namespace

TEST(PoweredExplicitGuidance, CircularOrbitFromDispersedStates) {
  dispersed_insertions(goal_of(300e3, 300e3, 51.6), "300 km circular, 51.6 deg");
}

// The same dispersed vehicles, guidance told only the nominal stage and the velocity its thrust
// gives (an accelerometer's): the closed loop absorbs the ±3 % in thrust and mass.
TEST(PoweredExplicitGuidance, CircularOrbitWithThrustSensed) {
  dispersed_insertions(goal_of(300e3, 300e3, 51.6), "300 km circular, thrust sensed", true);
}

TEST(PoweredExplicitGuidance, EllipticalOrbitFromDispersedStates) {
  dispersed_insertions(goal_of(200e3, 1000e3, 51.6), "200 x 1000 km, 51.6 deg");
}

namespace {

// Flies `stages` from the nominal start turned 0.2° out of the plane to `goal` (51.6°), and checks
// it against the bounds (100 m in both apsis heights, 0.001° in inclination, every update
// converged).
Insertion expect_insertion(const std::vector<TrueStage>& stages, const OrbitGoal& goal,
                           const char* name) {
  Vec3 r0, v0;
  start_state(100e3, 2800.0, 20.0 * kDegToRad, goal.inclination_rad, 0.2 * kDegToRad, r0, v0);
  const Insertion ins = fly_guided(stages, cutoff_target(goal, r0, v0), r0, v0);
  EXPECT_TRUE(ins.converged_at_start);
  EXPECT_TRUE(ins.reached_cutoff);
  EXPECT_EQ(ins.unconverged_updates, 0);
  const Errors e = orbit_errors(ins, goal);
  EXPECT_LT(e.periapsis_m, 100.0);
  EXPECT_LT(e.apoapsis_m, 100.0);
  EXPECT_LT(e.inclination_deg, 1e-3);
  std::printf(
      "[ guidance ] %s: periapsis %.3g m, apoapsis %.3g m, inclination %.3g deg, cut-off at "
      "%.1f s\n",
      name, e.periapsis_m, e.apoapsis_m, e.inclination_deg, ins.cutoff_time_s);
  return ins;
}

}  // namespace

// Two guided stages: the first burns out under guidance, the second (jettisoned to 12 t) is cut
// off by it.
TEST(PoweredExplicitGuidance, TwoStages) {
  const Insertion ins =
      expect_insertion({{400e3, 3300.0, 40e3, 120.0}, {100e3, 3450.0, 12e3, 300.0}},
                       goal_of(300e3, 300e3, 51.6), "two stages");
  EXPECT_EQ(ins.stages_used, 2);
}

// The upper stage throttled to 3 g₀ by the acceleration limit (from 223 s, 65 s before cut-off;
// full thrust would reach 7.6 g₀ at burnout), guidance told the limit: the constant-acceleration
// phase's thrust integrals. (Told nothing, guidance cut off 2.3 s early, 332 km short in
// periapsis: measured.)
TEST(PoweredExplicitGuidance, AccelerationLimitedStage) {
  TrueStage stage = kUpper;
  stage.max_acceleration_m_s2 = 3.0 * kStandardGravity;
  expect_insertion({stage}, goal_of(300e3, 300e3, 51.6), "3 g0 limit");
}

// Cut-off away from periapsis: at 250 km on the way up a 200 × 1000 km orbit.
TEST(PoweredExplicitGuidance, CutoffAwayFromPeriapsis) {
  OrbitGoal goal = goal_of(200e3, 1000e3, 51.6);
  goal.cutoff_height_m = 250e3;
  expect_insertion({kUpper}, goal, "200 x 1000 km cut off at 250 km");
}

// Too little propellant: the solution says so (not feasible), and the updates are still finite.
TEST(PoweredExplicitGuidance, ReportsAnInfeasibleBurn) {
  const OrbitGoal goal = goal_of(300e3, 300e3, 51.6);
  Vec3 r0, v0;
  start_state(150e3, 2000.0, 2.0 * kDegToRad, goal.inclination_rad, 0.0, r0, v0);
  const GuidedStage stage{120e3, 3400.0, 15e3, 100.0};
  const PegSolution s =
      update_peg({}, cutoff_target(goal, r0, v0), std::span(&stage, 1), 0.0, r0, v0, {});
  EXPECT_FALSE(s.feasible);
  EXPECT_TRUE(s.lambda_icp.allFinite());
}

// Stopped after 2 iterations the start is reported unconverged; the default limit (100) converges
// it (14 iterations measured) to |Δt_go| < 1 ms.
TEST(PoweredExplicitGuidance, ReportsNonConvergence) {
  const NominalStart n;
  PegSettings few;
  few.start_iterations = 2;
  const PegSolution cut_short = n.first_update(few);
  EXPECT_FALSE(cut_short.converged);
  EXPECT_EQ(cut_short.iterations, 2);
  const PegSolution full = n.first_update({});
  EXPECT_TRUE(full.converged);
  EXPECT_LT(full.iterations, PegSettings{}.start_iterations);
}

TEST(PoweredExplicitGuidance, RejectsBadInput) {
  const OrbitGoal goal = goal_of(300e3, 300e3, 51.6);
  Vec3 r0, v0;
  start_state(150e3, 5000.0, 0.0, goal.inclination_rad, 0.0, r0, v0);
  const CutoffTarget target = cutoff_target(goal, r0, v0);
  const GuidedStage no_thrust{0.0, 3400.0, 15e3, 100.0};
  EXPECT_THROW(update_peg({}, target, std::span(&no_thrust, 1), 0.0, r0, v0, {}), DomainError);
  EXPECT_THROW(update_peg({}, target, std::span<const GuidedStage>(), 0.0, r0, v0, {}),
               DomainError);
  EXPECT_THROW(cutoff_target(goal_of(300e3, 200e3, 51.6), r0, v0), DomainError);
  EXPECT_THROW(cutoff_target(goal_of(300e3, 300e3, 20.0), r0, v0), DomainError);  // < 28.5°
}

// Within the hold time of the predicted cut-off an update changes nothing but the flag: the
// command (λ, λ̇, t_λ) and the cut-off time are those of the last update before it.
TEST(PoweredExplicitGuidance, HoldsTheCommandNearCutoff) {
  const NominalStart n;
  PegSettings settings;
  const PegSolution start = n.first_update(settings);
  ASSERT_TRUE(start.converged);
  ASSERT_TRUE(start.feasible);
  const double t = start.cutoff_time_s() - 0.5 * settings.hold_time_s;
  const PegSolution held =
      update_peg(settings, n.target, std::span(&n.stage, 1), t, 1.01 * n.r0, 1.1 * n.v0, start);
  EXPECT_TRUE(held.holding);
  EXPECT_EQ(held.cutoff_time_s(), start.cutoff_time_s());
  EXPECT_EQ(held.lambda_icp, start.lambda_icp);
  EXPECT_EQ(held.lambda_dot_icp_1_s, start.lambda_dot_icp_1_s);
  EXPECT_EQ(held.thrust_direction(t), start.thrust_direction(t));
}
