// Seed 2's planar models and their integration; see the header for the equations and
// conventions.
#include "ascent/dynamics/planar.hpp"

#include <algorithm>
#include <boost/numeric/odeint.hpp>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

namespace ascent {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

void require_non_negative(double x, const char* what) {
  if (!(std::isfinite(x) && x >= 0.0)) throw DomainError(std::string(what) + " must be >= 0");
}

void require_positive(double x, const char* what) {
  if (!(std::isfinite(x) && x > 0.0)) throw DomainError(std::string(what) + " must be > 0");
}

// The first node of a table strictly after t (+∞ if none).
double next_node_after(const LinearTable& table, double t) {
  if (table.empty()) return kInf;
  const auto xs = table.x();
  const auto it = std::upper_bound(xs.begin(), xs.end(), t);
  return it == xs.end() ? kInf : *it;
}

double table_or_zero(const LinearTable& table, double t) { return table.empty() ? 0.0 : table(t); }

double density_factor(double r, double planet_radius, double scale_height) {
  return scale_height > 0.0 ? std::exp(-(r - planet_radius) / scale_height) : 1.0;
}

void check_mass(double m, double t) {
  if (!(m > 0.0)) {
    throw DomainError("planar model: the mass reached " + std::to_string(m) + " kg at t = " +
                      std::to_string(t) + " s (the burn consumed more than the vehicle)");
  }
}

// Acceleration components (a_r, a_θ) from drag D, lift L and thrust E at χ above the horizontal,
// without gravity (seed §2.3–2.4.1; lift along L̂ = cos Φ r̂ − sin Φ θ̂).
struct PolarAcceleration {
  double r = 0.0, theta = 0.0;
};
PolarAcceleration polar_force_acceleration(double sin_phi, double cos_phi, double drag, double lift,
                                           double thrust, double chi, double m) {
  return {(-drag * sin_phi + lift * cos_phi + thrust * std::sin(chi)) / m,
          (-drag * cos_phi - lift * sin_phi + thrust * std::cos(chi)) / m};
}

// ------------------------------------------------------------------------------- the engine

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wuninitialized"
#endif

template <std::size_t N, class Model>
PlanarRun<N> run_planar(const Model& model, const std::array<double, N>& x0, double t0,
                        const PlanarRunSettings& rs) {
  namespace odeint = boost::numeric::odeint;
  using S = std::array<double, N>;
  const PlanarIntegratorSettings& is = rs.integrator;
  require_finite(t0, "initial time");
  for (double v : x0) require_finite(v, "initial state");
  if (!(std::isfinite(rs.t_end_s) && rs.t_end_s >= t0)) {
    throw DomainError("planar run: t_end must be finite and >= t0");
  }
  require_non_negative(rs.output_step_s, "output step");
  require_positive(is.relative_tolerance, "relative tolerance");
  require_non_negative(is.absolute_tolerance, "absolute tolerance");
  require_positive(is.initial_step_s, "initial step");
  require_positive(is.max_step_s, "maximum step");
  require_positive(is.event_time_tolerance_s, "event time tolerance");

  PlanarRun<N> out;
  bool burning = model.burning(t0);
  auto system = [&model, &burning](const S& x, S& dxdt, double t) {
    model.rhs(x, dxdt, t, burning);
  };
  auto dense = odeint::make_dense_output(is.absolute_tolerance, is.relative_tolerance,
                                         is.max_step_s, odeint::runge_kutta_dopri5<S>());

  double t = t0;
  S x = x0;
  std::size_t k_out = 0;
  auto emit_samples = [&](double t_hi, auto&& state_at) {
    if (!(rs.output_step_s > 0.0)) return;
    for (;;) {
      const double ts = t0 + static_cast<double>(k_out) * rs.output_step_s;
      if (ts > t_hi || ts > rs.t_end_s) return;
      PlanarSample<N> s;
      s.t_s = ts;
      state_at(ts, s.x);
      out.samples.push_back(s);
      ++k_out;
    }
  };
  auto finish = [&](double tf, const S& xf) {
    out.final.t_s = tf;
    out.final.x = xf;
    return out;
  };
  if (rs.t_end_s == t0) {
    emit_samples(t0, [&](double, S& xs) { xs = x0; });
    return finish(t0, x0);
  }

  dense.initialize(x, t, std::min(is.initial_step_s, rs.t_end_s - t0));
  const double tol = is.event_time_tolerance_s;

  // Sign-change test of g from g0 to g1: decreasing only (events) or either way (switches).
  auto crossed = [](double g0, double g1, bool decreasing_only) {
    if (g0 > 0.0 && g1 <= 0.0) return true;
    return !decreasing_only && g0 < 0.0 && g1 >= 0.0;
  };
  // Illinois regula falsi on the dense output of the last step, for g crossing over [a, b];
  // returns the right end of a bracket no wider than tol (so g has crossed there).
  auto locate = [&](auto&& g, double a, double ga, double b, double gb) {
    const double s0 = ga > 0.0 ? 1.0 : -1.0;
    int side = 0;
    S xm;
    for (int it = 0; it < 400 && b - a > tol; ++it) {
      double m = b - gb * (b - a) / (gb - ga);
      // Every fourth iteration, or when the secant leaves the bracket, bisect.
      if (!(m > a && m < b) || it % 4 == 3) m = 0.5 * (a + b);
      dense.calc_state(m, xm);
      const double gm = g(xm);
      if (gm * s0 <= 0.0) {  // crossed: [a, m]
        b = m;
        gb = gm;
        if (side == 1) ga *= 0.5;
        side = 1;
      } else {
        a = m;
        ga = gm;
        if (side == -1) gb *= 0.5;
        side = -1;
      }
    }
    return b;
  };
  auto apex = [&model](const S& s) { return model.apex_function(s); };
  auto impact = [&model](const S& s) { return model.impact_function(s); };

  for (;;) {
    if (++out.steps > is.max_steps) {
      throw DomainError("planar run: more than " + std::to_string(is.max_steps) +
                        " steps (tolerances too tight or the state diverges)");
    }
    const double t_break = model.next_breakpoint_after(t);
    const double t_limit = std::min(rs.t_end_s, t_break);
    if (dense.current_time_step() > t_limit - t) dense.initialize(x, t, t_limit - t);
    dense.do_step(system);
    double t_new = dense.current_time();
    const bool landed = std::abs(t_new - t_limit) <= 1e-13 * std::max(1.0, std::abs(t_limit));
    if (landed) t_new = t_limit;
    const S x_new = dense.current_state();
    for (double v : x_new) {
      if (!std::isfinite(v)) {
        throw DomainError(
            "planar run: the state became non-finite at t = " + std::to_string(t_new) + " s");
      }
    }

    // Earliest crossing inside the step among the events and the smoothness switches.
    double t_star = kInf;
    auto consider = [&](auto&& g, bool decreasing_only) {
      const double g0 = g(x), g1 = g(x_new);
      if (crossed(g0, g1, decreasing_only)) t_star = std::min(t_star, locate(g, t, g0, t_new, g1));
    };
    consider(apex, true);
    consider(impact, true);
    const auto sw0 = model.switches(x), sw1 = model.switches(x_new);
    for (std::size_t i = 0; i < Model::kSwitches; ++i) {
      if (crossed(sw0[i], sw1[i], false)) {
        consider([&model, i](const S& s) { return model.switches(s)[i]; }, false);
      }
    }

    const bool crossing = t_star < kInf;
    double t_next = t_new;
    S x_next = x_new;
    if (crossing && t_star < t_new) {
      t_next = t_star;
      dense.calc_state(t_star, x_next);
    }
    emit_samples(t_next, [&](double ts, S& xs) {
      if (ts == t_new) {
        xs = x_new;
      } else {
        dense.calc_state(ts, xs);
      }
    });
    if (crossing) {
      if (crossed(apex(x), apex(x_next), true)) {
        out.events.push_back({PlanarEventKind::apex, t_next, x_next});
      }
      if (crossed(impact(x), impact(x_next), true)) {
        out.events.push_back({PlanarEventKind::impact, t_next, x_next});
        if (rs.stop_at_impact) {
          out.impacted = true;
          return finish(t_next, x_next);
        }
      }
    }
    t = t_next;
    x = x_next;
    bool restart = crossing;
    if (t_next == t_new && landed && t_limit == t_break) {  // a discontinuity of the model
      if (t == model.burnout_time_s()) out.events.push_back({PlanarEventKind::burnout, t, x});
      burning = model.burning(t);
      restart = true;
    }
    if (t_next == t_new && landed && t_limit == rs.t_end_s) return finish(t, x);
    if (restart) dense.initialize(x, t, dense.current_time_step());
  }
}

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

template <std::size_t N, class Model>
std::array<double, N> propagate_planar(const Model& model, const std::array<double, N>& x0,
                                       double t0, double t1, const PlanarIntegratorSettings& is) {
  PlanarRunSettings rs;
  rs.t_end_s = t1;
  rs.stop_at_impact = false;
  rs.integrator = is;
  return run_planar<N>(model, x0, t0, rs).final.x;
}

}  // namespace

const char* to_string(PlanarEventKind kind) {
  switch (kind) {
    case PlanarEventKind::apex:
      return "apex";
    case PlanarEventKind::impact:
      return "impact";
    case PlanarEventKind::burnout:
      return "burnout";
  }
  return "?";
}

// ------------------------------------------------------------------------------- flat model

FlatModel::FlatModel(const FlatModelSettings& s) : s_(s) {
  require_non_negative(s.surface_gravity_m_s2, "flat model: gravity g");
  require_positive(s.planet_radius_m, "flat model: planet radius");
  require_non_negative(s.drag_k_kg_m, "flat model: drag constant k");
  require_non_negative(s.mass_flow_kg_s, "flat model: mass flow");
  require_non_negative(s.exhaust_speed_m_s, "flat model: exhaust speed");
  require_finite(s.thrust_angle_rad, "flat model: thrust angle");
  require_non_negative(s.burn_time_s, "flat model: burn time");
}

double FlatModel::gravity_m_s2(double y) const {
  if (s_.gravity == FlatGravity::uniform) return s_.surface_gravity_m_s2;
  const double ratio = s_.planet_radius_m / (s_.planet_radius_m + y);
  return s_.surface_gravity_m_s2 * ratio * ratio;
}

void FlatModel::rhs(const FlatState& x, FlatState& dxdt, double t, bool burn) const {
  const double m = x[4], vx = x[2], vy = x[3];
  check_mass(m, t);
  double ax = 0.0, ay = -gravity_m_s2(x[1]);
  switch (s_.drag) {
    case DragLaw::none:
      break;
    case DragLaw::separable:  // seed §1.2
      ax -= s_.drag_k_kg_m * vx * std::abs(vx) / m;
      ay -= s_.drag_k_kg_m * vy * std::abs(vy) / m;
      break;
    case DragLaw::quadratic: {
      const double v = std::hypot(vx, vy);
      ax -= s_.drag_k_kg_m * v * vx / m;
      ay -= s_.drag_k_kg_m * v * vy / m;
      break;
    }
  }
  double mdot = 0.0;
  if (burn) {  // §1.3: E = q v_e at α_E
    const double e = s_.mass_flow_kg_s * s_.exhaust_speed_m_s;
    ax += e * std::cos(s_.thrust_angle_rad) / m;
    ay += e * std::sin(s_.thrust_angle_rad) / m;
    mdot = -s_.mass_flow_kg_s;
  }
  dxdt = {vx, vy, ax, ay, mdot};
}

double FlatModel::next_breakpoint_after(double t) const {
  const double tb = burnout_time_s();
  return tb > t ? tb : kInf;
}

std::array<double, FlatModel::kSwitches> FlatModel::switches(const FlatState& x) const {
  if (s_.drag == DragLaw::separable && s_.drag_k_kg_m > 0.0) return {x[2], x[3]};
  return {1.0, 1.0};
}

FlatState flat_launch_state(double v, double elevation, double m, double x0, double y0) {
  return {x0, y0, v * std::cos(elevation), v * std::sin(elevation), m};
}

// ------------------------------------------------------------------------------ polar model

double polar_speed(double r, double r_dot, double theta_dot) {
  return std::hypot(r_dot, r * theta_dot);
}

double polar_flight_path_angle(double r, double r_dot, double theta_dot) {
  return std::atan2(r_dot, r * theta_dot);
}

PolarModel::PolarModel(PolarModelSettings s) : s_(std::move(s)) {
  require_non_negative(s_.surface_gravity_m_s2, "polar model: gravity g");
  require_positive(s_.planet_radius_m, "polar model: planet radius");
  require_non_negative(s_.drag_k_kg_m, "polar model: drag constant k");
  require_finite(s_.lift_c_kg_m, "polar model: lift constant c");
  require_non_negative(s_.density_scale_height_m, "polar model: density scale height");
  require_non_negative(s_.mass_flow_kg_s, "polar model: mass flow");
  require_non_negative(s_.exhaust_speed_m_s, "polar model: exhaust speed");
  require_non_negative(s_.burn_time_s, "polar model: burn time");
  kappa_ = s_.surface_gravity_m_s2 * s_.planet_radius_m * s_.planet_radius_m;
}

void PolarModel::rhs(const PolarState& x, PolarState& dxdt, double t, bool burn) const {
  const double r = x[0], r_dot = x[2], theta_dot = x[3], m = x[4];
  check_mass(m, t);
  if (!(r > 0.0)) throw DomainError("polar model: r must be > 0");
  const double vt = r * theta_dot;
  const double v = std::hypot(r_dot, vt);
  const double sin_phi = v > 0.0 ? r_dot / v : 0.0;
  const double cos_phi = v > 0.0 ? vt / v : 1.0;
  const double f = density_factor(r, s_.planet_radius_m, s_.density_scale_height_m);
  const double drag = s_.drag_k_kg_m * f * v * v;
  const double lift = s_.lift_c_kg_m * f * v * v;
  double thrust = 0.0, chi = 0.0, mdot = 0.0;
  if (burn) {
    thrust = s_.mass_flow_kg_s * s_.exhaust_speed_m_s;
    const double angle = table_or_zero(s_.thrust_angle_rad, t);
    chi = s_.thrust_reference == ThrustReference::velocity ? std::atan2(sin_phi, cos_phi) + angle
                                                           : angle;
    mdot = -s_.mass_flow_kg_s;
  }
  const PolarAcceleration a =
      polar_force_acceleration(sin_phi, cos_phi, drag, lift, thrust, chi, m);
  dxdt = {r_dot, theta_dot, r * theta_dot * theta_dot - kappa_ / (r * r) + a.r,
          (a.theta - 2.0 * r_dot * theta_dot) / r, mdot};
}

double PolarModel::next_breakpoint_after(double t) const {
  const double tb = burnout_time_s();
  return std::min(tb > t ? tb : kInf, next_node_after(s_.thrust_angle_rad, t));
}

PolarState polar_launch_state(double r, double theta, double v, double phi, double m) {
  if (!(r > 0.0)) throw DomainError("polar launch state: r must be > 0");
  return {r, theta, v * std::sin(phi), v * std::cos(phi) / r, m};
}

// ------------------------------------------------------------------------------ pitch model

double trim_gimbal_angle(double drag, double lift, double alpha, double b, double thrust,
                         double b_e) {
  const double aero = drag * b * std::sin(alpha) + lift * b * std::cos(alpha);
  const double control = thrust * b_e;
  if (aero == 0.0) return 0.0;
  const double arg = control > 0.0 ? aero / control : kInf;
  if (!(std::abs(arg) <= 1.0)) {
    throw DomainError(
        "no trim gimbal angle exists: the aerodynamic moment |D b sin(alpha) + L b cos(alpha)| "
        "= " +
        std::to_string(std::abs(aero)) +
        " N m exceeds the largest gimbal moment E b_E = " + std::to_string(control) +
        " N m (D = " + std::to_string(drag) + " N, L = " + std::to_string(lift) +
        " N, alpha = " + std::to_string(alpha) + " rad, E = " + std::to_string(thrust) + " N)");
  }
  return std::asin(arg);
}

PitchModel::PitchModel(PitchModelSettings s) : s_(std::move(s)) {
  require_non_negative(s_.surface_gravity_m_s2, "pitch model: gravity g");
  require_positive(s_.planet_radius_m, "pitch model: planet radius");
  require_non_negative(s_.drag_k_kg_m, "pitch model: drag constant k");
  require_finite(s_.lift_c_kg_m, "pitch model: lift constant c0");
  require_finite(s_.lift_c_per_rad_kg_m, "pitch model: lift slope c_alpha");
  require_non_negative(s_.density_scale_height_m, "pitch model: density scale height");
  require_non_negative(s_.mass_flow_kg_s, "pitch model: mass flow");
  require_non_negative(s_.exhaust_speed_m_s, "pitch model: exhaust speed");
  require_non_negative(s_.burn_time_s, "pitch model: burn time");
  require_positive(s_.pitch_inertia_kg_m2, "pitch model: pitch inertia I");
  require_finite(s_.cp_ahead_of_cm_m, "pitch model: centre-of-pressure distance b");
  require_non_negative(s_.gimbal_behind_cm_m, "pitch model: gimbal distance b_E");
  kappa_ = s_.surface_gravity_m_s2 * s_.planet_radius_m * s_.planet_radius_m;
}

PitchForces PitchModel::evaluate(const PitchState& x, double t, bool burn) const {
  const double r = x[0], r_dot = x[2], theta_dot = x[3], m = x[4], psi = x[5];
  check_mass(m, t);
  if (!(r > 0.0)) throw DomainError("pitch model: r must be > 0");
  PitchForces p;
  const double vt = r * theta_dot;
  const double v = std::hypot(r_dot, vt);
  const double sin_phi = v > 0.0 ? r_dot / v : 0.0;
  const double cos_phi = v > 0.0 ? vt / v : 1.0;
  p.speed_m_s = v;
  p.flight_path_angle_rad = std::atan2(sin_phi, cos_phi);
  p.angle_of_attack_rad = psi - p.flight_path_angle_rad;
  const double alpha = p.angle_of_attack_rad;
  const double f = density_factor(r, s_.planet_radius_m, s_.density_scale_height_m);
  p.drag_N = s_.drag_k_kg_m * f * v * v;
  p.lift_N = (s_.lift_c_kg_m + s_.lift_c_per_rad_kg_m * alpha) * f * v * v;
  p.thrust_N = burn ? s_.mass_flow_kg_s * s_.exhaust_speed_m_s : 0.0;
  const double b = s_.cp_ahead_of_cm_m, b_e = s_.gimbal_behind_cm_m;
  if (s_.gimbal_law == GimbalLaw::trim) {
    try {
      p.gimbal_angle_rad = trim_gimbal_angle(p.drag_N, p.lift_N, alpha, b, p.thrust_N, b_e);
    } catch (const DomainError& e) {
      throw DomainError(std::string(e.what()) + " at t = " + std::to_string(t) + " s, altitude " +
                        std::to_string(r - s_.planet_radius_m) + " m");
    }
  } else {
    p.gimbal_angle_rad = table_or_zero(s_.gimbal_angle_rad, t);
  }
  const double beta = p.gimbal_angle_rad;
  p.pitching_moment_N_m = p.drag_N * b * std::sin(alpha) + p.lift_N * b * std::cos(alpha) -
                          p.thrust_N * b_e * std::sin(beta);
  const PolarAcceleration a =
      polar_force_acceleration(sin_phi, cos_phi, p.drag_N, p.lift_N, p.thrust_N, psi + beta, m);
  p.r_ddot_m_s2 = r * theta_dot * theta_dot - kappa_ / (r * r) + a.r;
  p.theta_ddot_rad_s2 = (a.theta - 2.0 * r_dot * theta_dot) / r;
  p.pitch_ddot_rad_s2 = p.pitching_moment_N_m / s_.pitch_inertia_kg_m2 + p.theta_ddot_rad_s2;
  return p;
}

void PitchModel::rhs(const PitchState& x, PitchState& dxdt, double t, bool burn) const {
  const PitchForces p = evaluate(x, t, burn);
  dxdt = {x[2],
          x[3],
          p.r_ddot_m_s2,
          p.theta_ddot_rad_s2,
          burn ? -s_.mass_flow_kg_s : 0.0,
          x[6],
          p.pitch_ddot_rad_s2};
}

double PitchModel::next_breakpoint_after(double t) const {
  const double tb = burnout_time_s();
  const double node =
      s_.gimbal_law == GimbalLaw::commanded ? next_node_after(s_.gimbal_angle_rad, t) : kInf;
  return std::min(tb > t ? tb : kInf, node);
}

double angle_of_attack(const PitchState& x) {
  return x[5] - polar_flight_path_angle(x[0], x[2], x[3]);
}

PitchState pitch_launch_state(double r, double theta, double v, double phi, double m, double alpha0,
                              double pitch_rate) {
  const PolarState p = polar_launch_state(r, theta, v, phi, m);
  return {p[0], p[1], p[2], p[3], p[4], phi + alpha0, pitch_rate};
}

// ------------------------------------------------------------------------------ integration

PlanarRun<5> fly(const FlatModel& model, const FlatState& x0, double t0,
                 const PlanarRunSettings& s) {
  return run_planar<5>(model, x0, t0, s);
}
PlanarRun<5> fly(const PolarModel& model, const PolarState& x0, double t0,
                 const PlanarRunSettings& s) {
  return run_planar<5>(model, x0, t0, s);
}
PlanarRun<7> fly(const PitchModel& model, const PitchState& x0, double t0,
                 const PlanarRunSettings& s) {
  return run_planar<7>(model, x0, t0, s);
}

FlatState propagate(const FlatModel& model, const FlatState& x0, double t0, double t1,
                    const PlanarIntegratorSettings& s) {
  return propagate_planar<5>(model, x0, t0, t1, s);
}
PolarState propagate(const PolarModel& model, const PolarState& x0, double t0, double t1,
                     const PlanarIntegratorSettings& s) {
  return propagate_planar<5>(model, x0, t0, t1, s);
}
PitchState propagate(const PitchModel& model, const PitchState& x0, double t0, double t1,
                     const PlanarIntegratorSettings& s) {
  return propagate_planar<7>(model, x0, t0, t1, s);
}

}  // namespace ascent
