// Linear and bilinear tangent steering (include/ascent/guidance/tangent_steering.hpp) in the
// problem where the linear tangent law is optimal: Bryson & Ho, Applied Optimal Control (1975),
// §2.7, minimum time to reach a height h with a horizontal speed u (vertical speed 0) at constant
// thrust acceleration over a flat Earth in uniform gravity, without drag.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "ascent/guidance/tangent_steering.hpp"
#include "fly.hpp"

using namespace ascent;
using ascent::test_guidance::fly;

namespace {

using State4 = std::array<double, 4>;  // x, y, u, v

// The flat-Earth point mass steered by a tangent law: up is y, downrange x.
struct FlatFlight {
  double thrust_acceleration, gravity;
  TangentSteeringLaw law;
  void operator()(const State4& s, State4& ds, double t) const {
    const SteeringPlaneAxes axes{Vec3::UnitY(), Vec3::UnitX()};
    const Vec3 dir = tangent_thrust_direction(law, t, axes);
    ds = {s[2], s[3], thrust_acceleration * dir.x(), thrust_acceleration * dir.y() - gravity};
  }
};

State4 fly_law(const LinearTangentProblem& p, const TangentSteeringLaw& law, double T) {
  FlatFlight f{p.thrust_acceleration_m_s2, p.gravity_m_s2, law};
  return fly<4>(f, State4{0.0, 0.0, 0.0, 0.0}, 0.0, T, 1e-12);
}

// The lunar ascent (Apollo LM ascent stage: a_T ≈ 3 m/s², lunar gravity 1.62 m/s², an 18 km,
// 1.69 km/s insertion) and an Earth-like case at 2 g₀.
const LinearTangentProblem kLunar{3.0, 1.62, 18e3, 1690.0};
const LinearTangentProblem kEarthLike{2.0 * kStandardGravity, kStandardGravity, 150e3, 3000.0};

// The law (a, b, c = 1, d) and T of the bilinear family for a given d that meets the three end
// conditions, by Newton's method on the integrated flight (Jacobian by central differences).
struct Bilinear {
  double a, b, T;
};
Bilinear solve_bilinear(const LinearTangentProblem& p, double d, Bilinear x) {
  const auto residual = [&](const Bilinear& z) {
    const State4 e = fly_law(p, {z.a, z.b, 1.0, d, 0.0}, z.T);
    return Vec3((e[1] - p.height_m) / p.height_m,
                (e[2] - p.horizontal_speed_m_s) / p.horizontal_speed_m_s,
                e[3] / p.horizontal_speed_m_s);
  };
  for (int it = 0; it < 20; ++it) {
    const Vec3 r = residual(x);
    if (r.norm() < 1e-11) break;
    Mat3 jac;
    const double steps[3] = {1e-6 * (1.0 + std::abs(x.a)), 1e-6 * (1e-3 + std::abs(x.b)),
                             1e-6 * x.T};
    for (int j = 0; j < 3; ++j) {
      Bilinear up = x, down = x;
      (j == 0 ? up.a : j == 1 ? up.b : up.T) += steps[j];
      (j == 0 ? down.a : j == 1 ? down.b : down.T) -= steps[j];
      jac.col(j) = (residual(up) - residual(down)) / (2.0 * steps[j]);
    }
    const Vec3 dx = jac.partialPivLu().solve(-r);
    x = {x.a + dx[0], x.b + dx[1], x.T + dx[2]};
  }
  return x;
}

}  // namespace

TEST(TangentSteering, ElevationAndDirection) {
  // tan θ = (1 + 2τ)/(1 + τ) at τ = 1: θ = atan(3/2); direction unit, sin θ up + cos θ downrange.
  const TangentSteeringLaw law{1.0, 2.0, 1.0, 1.0, 5.0};
  EXPECT_NEAR(tangent_elevation_rad(law, 6.0), std::atan(1.5), 1e-15);
  const SteeringPlaneAxes axes{Vec3::UnitZ(), Vec3::UnitX()};
  const Vec3 dir = tangent_thrust_direction(law, 6.0, axes);
  EXPECT_NEAR(dir.norm(), 1.0, 4e-16);  // NOTE: 2 ulp
  EXPECT_NEAR(dir.z(), std::sin(std::atan(1.5)), 1e-15);
  EXPECT_NEAR(dir.x(), std::cos(std::atan(1.5)), 1e-15);
}

TEST(TangentSteering, PlaneAxes) {
  // At (lat 0, lon 0): azimuth 90° is east (+y), 0° north (+z); a plane of normal +z moves
  // eastward too.
  const Vec3 r(6.4e6, 0.0, 0.0);
  EXPECT_LT((steering_axes_from_azimuth(r, 0.5 * kPi).downrange - Vec3::UnitY()).norm(), 1e-15);
  EXPECT_LT((steering_axes_from_azimuth(r, 0.0).downrange - Vec3::UnitZ()).norm(), 1e-15);
  EXPECT_LT((steering_axes_from_plane(r, Vec3::UnitZ()).downrange - Vec3::UnitY()).norm(), 1e-15);
  EXPECT_LT((steering_axes_from_plane(r, Vec3::UnitZ()).up - Vec3::UnitX()).norm(), 1e-15);
  EXPECT_THROW(steering_axes_from_azimuth(Vec3(0.0, 0.0, 6.4e6), 0.0), DomainError);
  EXPECT_THROW(steering_axes_from_plane(r, Vec3::UnitX()), DomainError);
}

// The closed form meets its own end conditions (rounding: 1e-12 relative), and the law it gives,
// integrated by Dormand–Prince at 1e-12, reaches the target to 1e-6 relative (the bound;
// the integration's global error, some 1e-10 here, is far inside it).
TEST(TangentSteering, LinearTangentReachesTheTarget) {
  for (const LinearTangentProblem& p : {kLunar, kEarthLike}) {
    const LinearTangentSolution s = solve_linear_tangent(p);
    const LinearTangentState closed = linear_tangent_state(p.thrust_acceleration_m_s2, p.gravity_m_s2,
                                                  s.tan_theta0, s.rate_1_s, s.time_s);
    EXPECT_NEAR(closed.y_m, p.height_m, 1e-12 * p.height_m);
    EXPECT_NEAR(closed.u_m_s, p.horizontal_speed_m_s, 1e-12 * p.horizontal_speed_m_s);
    EXPECT_NEAR(closed.v_m_s, 0.0, 1e-12 * p.horizontal_speed_m_s);
    EXPECT_NEAR(s.tan_thetaf, s.tan_theta0 - s.rate_1_s * s.time_s, 1e-12);
    const State4 end = fly_law(p, s.law(), s.time_s);
    std::printf("[ tangent ] integrated end: Δh/h = %.2g, Δu/u = %.2g, v/u = %.2g\n",
                (end[1] - p.height_m) / p.height_m,
                (end[2] - p.horizontal_speed_m_s) / p.horizontal_speed_m_s,
                end[3] / p.horizontal_speed_m_s);
    EXPECT_NEAR(end[0], s.downrange_m, 1e-6 * s.downrange_m);
    EXPECT_NEAR(end[1], p.height_m, 1e-6 * p.height_m);
    EXPECT_NEAR(end[2], p.horizontal_speed_m_s, 1e-6 * p.horizontal_speed_m_s);
    EXPECT_NEAR(end[3], 0.0, 1e-6 * p.horizontal_speed_m_s);
  }
}

// Optimality: in the bilinear family tan θ = (a + b t)/(1 + d t) the end conditions leave one
// free parameter, d. Solved numerically (Newton on the integrated flight, to residuals below
// 1e-11), d = 0 gives the closed form's law and time to 1e-6 relative (the bound; below
// 1e-13 measured), and d = ±0.1/T (a 10 % change of the
// denominator over the burn) both take longer: the linear tangent law is the minimum. The excess
// is second order in d; it is asserted above 1e-7 T, some thousand times the solve's error.
TEST(TangentSteering, LinearTangentIsTheMinimumTime) {
  for (const LinearTangentProblem& p : {kLunar, kEarthLike}) {
    const LinearTangentSolution s = solve_linear_tangent(p);
    // NOTE: from a start 5 % off in each parameter, so that d = 0 is an independent solve.
    const Bilinear start{1.05 * s.tan_theta0, -0.95 * s.rate_1_s, 1.05 * s.time_s};
    const Bilinear at0 = solve_bilinear(p, 0.0, start);
    EXPECT_NEAR(at0.T, s.time_s, 1e-6 * s.time_s);
    EXPECT_NEAR(at0.a, s.tan_theta0, 1e-6 * std::abs(s.tan_theta0));
    EXPECT_NEAR(at0.b, -s.rate_1_s, 1e-6 * s.rate_1_s);
    for (const double d : {0.1 / s.time_s, -0.1 / s.time_s}) {
      const Bilinear other = solve_bilinear(p, d, start);
      const State4 e = fly_law(p, {other.a, other.b, 1.0, d, 0.0}, other.T);
      ASSERT_NEAR(e[1], p.height_m, 1e-8 * p.height_m);  // the constraints are met
      EXPECT_GT(other.T - s.time_s, 1e-7 * s.time_s) << "d = " << d;
      std::printf("[ tangent ] d = %+.3g 1/s: T − T* = %.3g s\n", d, other.T - s.time_s);
    }
    std::printf(
        "[ tangent ] T* = %.9g s, tan θ0 = %.9g, c = %.9g 1/s; numerical d = 0 solve: "
        "ΔT/T = %.2g, Δa/a = %.2g, Δb/b = %.2g\n",
        s.time_s, s.tan_theta0, s.rate_1_s, (at0.T - s.time_s) / s.time_s,
        (at0.a - s.tan_theta0) / s.tan_theta0, (at0.b + s.rate_1_s) / s.rate_1_s);
  }
}

TEST(TangentSteering, RejectsProblemsOutsideTheContract) {
  EXPECT_THROW(solve_linear_tangent({1.0, 1.0, 1e3, 100.0}), DomainError);  // a_T ≤ g
  EXPECT_THROW(solve_linear_tangent({3.0, 1.62, -1.0, 100.0}), DomainError);
  EXPECT_THROW(solve_linear_tangent({3.0, 1.62, 1e3, 0.0}), DomainError);
}
