#include "ascent/simulation/simulation.hpp"

#include <GeographicLib/Geodesic.hpp>
#include <algorithm>
#include <cmath>

#include "ascent/dynamics/flight_model.hpp"
#include "ascent/integration/integrator.hpp"

namespace ascent {

const char* to_string(EventKind kind) {
  switch (kind) {
    case EventKind::start:
      return "start";
    case EventKind::liftoff:
      return "liftoff";
    case EventKind::rail_exit:
      return "rail_exit";
    case EventKind::ignition:
      return "ignition";
    case EventKind::burnout:
      return "burnout";
    case EventKind::booster_jettison:
      return "booster_jettison";
    case EventKind::stage_separation:
      return "stage_separation";
    case EventKind::fairing_jettison:
      return "fairing_jettison";
    case EventKind::mach_one:
      return "mach_one";
    case EventKind::max_dynamic_pressure:
      return "max_dynamic_pressure";
    case EventKind::apogee:
      return "apogee";
    case EventKind::parachute_trigger:
      return "parachute_trigger";
    case EventKind::parachute_deployed:
      return "parachute_deployed";
    case EventKind::steering_switch:
      return "steering_switch";
    case EventKind::orbit_insertion:
      return "orbit_insertion";
    case EventKind::impact:
      return "impact";
    case EventKind::end_time:
      return "end_time";
  }
  return "unknown";
}

namespace {

// The forces of the last evaluation at a step's end point, kept for the switching functions there.
struct StepEndForces {
  double t = std::numeric_limits<double>::quiet_NaN();
  State x{};
  ForceSample f;      ///< in ICP axes (off the rail only)
  Vec3 a_icp_m_s2{};  ///< the inertial acceleration built from them
};

struct CartesianSystem {
  /// x = (r, v, m): ṙ = v and ṁ independent of x, which cartesian_jacobian's W keeps exactly.
  static constexpr int second_order_dimension = 3;
  const FlightModel* model = nullptr;
  long* evaluations = nullptr;
  StepEndForces* step_end_forces = nullptr;
  void operator()(const State& x, State& dxdt, double t) const {
    ++*evaluations;
    model->cartesian_rhs(x, dxdt, t);
  }
  // NOTE: the events are looked at every step's end; their switching functions need the forces
  // there, which this evaluation has just built (Calisto: a third of the flight's force
  // evaluations outside the right-hand side).
  void step_end(const State& x, State& dxdt, double t) const {
    ++*evaluations;
    if (model->mode.on_rail) {
      step_end_forces->t = std::numeric_limits<double>::quiet_NaN();
      model->cartesian_rhs(x, dxdt, t);
      return;
    }
    model->cartesian_rhs(x, dxdt, t, &step_end_forces->f);
    step_end_forces->t = t;
    step_end_forces->x = x;
    step_end_forces->a_icp_m_s2 = Vec3(dxdt[3], dxdt[4], dxdt[5]);
  }
  void jacobian(const State& x, double t, Eigen::Matrix<double, 7, 7>& J) const {
    ++*evaluations;  // NOTE: about one force evaluation
    model->cartesian_jacobian(x, t, J);
  }
};

struct FlightPathSystem {
  const FlightModel* model = nullptr;
  long* evaluations = nullptr;
  void operator()(const State& x, State& dxdt, double t) const {
    ++*evaluations;
    model->flight_path_rhs(x, dxdt, t);
  }
};

enum class Switch {
  liftoff,
  rail_exit,
  mach_one,
  max_q,
  apogee,
  parachute_height,
  fairing_height,
  impact,
  insertion
};

struct StateEvent {
  Switch kind;
  int direction;  ///< +1: g rises through 0; −1: g falls through 0; 0: either
  int index = 0;  ///< parachute index
  bool armed = false;
  int sign = 0;  ///< last non-zero sign of g; 0 = none seen yet
};

enum class Timed {
  ignition,
  node,
  burnout,
  separation,
  fairing,
  parachute_trigger,
  parachute_deploy,
  steering,
  end
};

struct TimeEvent {
  double time;
  Timed kind;
  int index;
};

int sign_of(double g) { return g > 0.0 ? 1 : (g < 0.0 ? -1 : 0); }

/// Whether e's switching function, g at the sub-sample just taken, has crossed zero since the last
/// one in e's direction.
bool crosses(const StateEvent& e, double g) {
  const int s = sign_of(g);
  return s != 0 && e.sign != 0 && s != e.sign && (e.direction == 0 || s == e.direction);
}

class FlightRunner {
 public:
  FlightRunner(const MissionSettings& mission, SampleSink* sink)
      : mission_(mission),
        model_(mission),
        sink_(sink),
        cartesian_(mission.integrator),
        flight_path_(mission.integrator),
        geodesic_(mission.planet.equatorial_radius_m,
                  mission.planet.is_flat() ? 0.0 : mission.planet.flattening) {
    const IntegratorSettings& s = mission.integrator;
    if (s.event_subdivisions < 1) throw DomainError("event subdivisions must be >= 1");
    if (!(s.event_max_check_s > 0.0)) throw DomainError("event max check must be > 0 s");
    if (!(s.event_time_tolerance_s > 0.0)) throw DomainError("event tolerance must be > 0 s");
    if (!(mission.end.max_time_s > 0.0)) throw DomainError("end time must be > 0 s");
    time_events_.reserve(64 + 4 * model_.units.size());
    result_.events.reserve(64);
    launch_point_ = mission.launch ? mission.launch->site : mission.free_start->position;
  }

  FlightResult run() {
    // Initial state.
    const Planet& planet = mission_.planet;
    double t = 0.0;
    State x;
    const double m0 = mission_.vehicle.launch_mass();
    if (mission_.launch) {
      x = model_.from_relative(t, {model_.rail_origin_pcpf(), Vec3::Zero()}, m0);
    } else {
      const FreeStart& f = *mission_.free_start;
      if (f.inertial) {
        const Vec3& r = require_finite(f.r_icp_m, "start position");
        const Vec3& v = require_finite(f.v_icp_m_s, "start velocity");
        x = {r.x(), r.y(), r.z(), v.x(), v.y(), v.z(), m0};
        launch_point_ = model_.geodesy().to_geodetic(r);
      }
    }
    if (mission_.free_start && !mission_.free_start->inertial) {
      const FreeStart& f = *mission_.free_start;
      const Vec3 r = model_.geodesy().to_pcpf(f.position);
      const Mat3 C_ned = C_ned_pcpf(f.position.latitude_rad, f.position.longitude_rad);
      const Vec3 v =
          planet.is_flat()
              ? Vec3(f.v_rel_ned_m_s.y(), f.v_rel_ned_m_s.x(), -f.v_rel_ned_m_s.z())
              : Vec3(C_ned.transpose() * require_finite(f.v_rel_ned_m_s, "start velocity"));
      x = model_.from_relative(t, {r, v}, m0);
    }
    launch_height_ = launch_point_.height_m;
    events_ = {
        {Switch::liftoff, +1}, {Switch::rail_exit, +1}, {Switch::mach_one, 0},
        {Switch::max_q, -1},   {Switch::apogee, -1},    {Switch::fairing_height, +1},
        {Switch::impact, -1},  {Switch::insertion, +1},
    };
    for (std::size_t i = 0; i < mission_.vehicle.parachutes.size(); ++i)
      events_.push_back({Switch::parachute_height, -1, static_cast<int>(i)});
    g_at_b_.assign(events_.size(), 0.0);
    arm(Switch::liftoff, mission_.launch.has_value());
    // NOTE: air-data events start with the motion: on the pad q ≡ 0 and its rate is noise.
    arm(Switch::mach_one, !mission_.launch.has_value());
    arm(Switch::max_q, !mission_.launch.has_value());
    arm(Switch::fairing_height,
        mission_.vehicle.has_fairing && mission_.vehicle.fairing.trigger == FairingTrigger::height);
    arm(Switch::insertion, mission_.end.insertion != InsertionTarget::none);
    if (!mission_.launch) on_free_flight();

    // Timed events known at the start.
    schedule_stage_ignition(0, t);
    for (std::size_t k = 1; k < mission_.steering.phases.size(); ++k)
      if (mission_.steering.phases[k].start_trigger == SteeringTrigger::time)
        schedule(mission_.steering.phases[k].start_time_s, Timed::steering, static_cast<int>(k));
    if (mission_.vehicle.has_fairing && mission_.vehicle.fairing.trigger == FairingTrigger::time)
      schedule(mission_.vehicle.fairing.value, Timed::fairing, 0);
    for (std::size_t i = 0; i < mission_.vehicle.parachutes.size(); ++i)
      if (mission_.vehicle.parachutes[i].trigger == ParachuteTrigger::time)
        schedule(mission_.vehicle.parachutes[i].value, Timed::parachute_trigger,
                 static_cast<int>(i));
    schedule(mission_.end.max_time_s, Timed::end, 0);
    // NOTE: the steering tables are piecewise linear in time: their nodes are kinks in the thrust
    // direction, landed on like a thrust curve's (a step across one loses the method's order).
    for (const SteeringPhase& phase : mission_.steering.phases)
      for (const LinearTable* table :
           {&phase.epsilon_rad, &phase.mu_rad, &phase.elevation_rad, &phase.azimuth_rad})
        for (const double node : table->x())
          if (node > 0.0 && node < mission_.end.max_time_s)
            schedule(node, Timed::node, kSteeringNode);

    record(EventKind::start, "", t, x);
    emit_outputs_until(
        t, [&](double, State& out) { out = x; }, true);

    while (!done_) {
      process_time_events_at(t, x);
      if (done_) break;
      if (!lifted_off_checked_) check_liftoff_at(t, x);
      if (done_) break;
      integrate_segment(t, x);
    }
    finish(t, x);
    return std::move(result_);
  }

 private:
  // ---- scheduling -------------------------------------------------------------------------
  void schedule(double time, Timed kind, int index) { time_events_.push_back({time, kind, index}); }

  void schedule_stage_ignition(int stage, double t) {
    const auto& s = mission_.vehicle.stages[static_cast<std::size_t>(stage)];
    for (std::size_t u = 0; u < model_.units.size(); ++u)
      if (model_.units[u].stage == stage)
        schedule(t + s.ignition_delay_s + model_.units[u].unit.ignition_delay(), Timed::ignition,
                 static_cast<int>(u));
  }

  double next_time_event() const {
    double tn = std::numeric_limits<double>::infinity();
    for (const TimeEvent& e : time_events_) tn = std::min(tn, e.time);
    return tn;
  }

  void arm(Switch kind, bool on, int index = -1) {
    for (StateEvent& e : events_)
      if (e.kind == kind && (index < 0 || e.index == index)) {
        e.armed = on;
        e.sign = 0;
      }
  }

  void on_free_flight() {
    arm(Switch::rail_exit, false);
    arm(Switch::liftoff, false);
    arm(Switch::apogee, true);
    arm(Switch::impact, true);
  }

  // ---- timed events -----------------------------------------------------------------------
  void process_time_events_at(double t, State& x) {
    // NOTE: events scheduled by an action at the same instant (zero delays) run in this loop too.
    for (;;) {
      auto it =
          std::min_element(time_events_.begin(), time_events_.end(),
                           [](const TimeEvent& a, const TimeEvent& b) { return a.time < b.time; });
      if (it == time_events_.end() || it->time > t) return;
      const TimeEvent e = *it;
      time_events_.erase(it);
      apply_time_event(e, t, x);
      if (done_) return;
    }
  }

  // An action changed the forces or the state discontinuously: the next segment starts again from
  // the first step. NOTE: every such action calls this; the others (a thrust-curve node, a kink;
  // an apogee or parachute trigger, which only schedules) let the step carry over.
  void note_jump_in_forces() { only_kinks_since_last_segment_ = false; }

  void apply_time_event(const TimeEvent& e, double t, State& x) {
    FlightMode& mode = model_.mode;
    switch (e.kind) {
      case Timed::ignition: {
        UnitRuntime& u = model_.units[static_cast<std::size_t>(e.index)];
        u.burning = true;
        u.ignition_time_s = t;
        mode.power_on = true;
        note_jump_in_forces();
        schedule(t + u.unit.burn_time(), Timed::burnout, e.index);
        for (double tau : u.unit.breakpoints()) schedule(t + tau, Timed::node, e.index);
        record(EventKind::ignition, u.unit.name(), t, x);
        lifted_off_checked_ = mode.lifted_off;
        break;
      }
      case Timed::node:
        break;
      case Timed::burnout:
        cut_off(static_cast<std::size_t>(e.index), t, x);
        break;
      case Timed::separation: {
        const int s = e.index;
        const auto& stage = mission_.vehicle.stages[static_cast<std::size_t>(s)];
        double dropped = stage.structure_mass_kg;
        for (UnitRuntime& u : model_.units) {
          if (u.stage != s || !u.attached) continue;
          const double burnt =
              std::isnan(u.ignition_time_s)
                  ? 0.0
                  : u.unit.propellant_consumed(u.cutoff_time_s - u.ignition_time_s);
          dropped += u.unit.dry_mass() + u.unit.propellant_mass() - burnt;
          u.attached = false;
          u.burning = false;
        }
        drop_mass(x, dropped, stage.name);
        mode.stage = s + 1;
        record(EventKind::stage_separation, stage.name, t, x, dropped);
        schedule_stage_ignition(s + 1, t);
        break;
      }
      case Timed::fairing:
        if (mode.fairing_attached) jettison_fairing(t, x);
        break;
      case Timed::parachute_trigger: {
        const auto& p = mission_.vehicle.parachutes[static_cast<std::size_t>(e.index)];
        record(EventKind::parachute_trigger, p.name, t, x);
        schedule(t + p.lag_s, Timed::parachute_deploy, e.index);
        break;
      }
      case Timed::parachute_deploy: {
        const auto& p = mission_.vehicle.parachutes[static_cast<std::size_t>(e.index)];
        mode.parachute_cd_area_m2 += p.cd_area_m2;
        note_jump_in_forces();
        settled_under_parachute_ = false;
        steps_since_stiff_test_ = 0;
        use_parachute_tolerances();
        record(EventKind::parachute_deployed, p.name, t, x);
        break;
      }
      case Timed::steering:
        mode.steering_phase = e.index;
        note_jump_in_forces();
        record(EventKind::steering_switch, std::to_string(e.index), t, x);
        break;
      case Timed::end:
        record(EventKind::end_time, "", t, x);
        terminate("end time", t, x);
        break;
    }
  }

  void cut_off(std::size_t index, double t, State& x) {
    UnitRuntime& u = model_.units[index];
    if (!u.burning) return;
    u.burning = false;
    u.cutoff_time_s = t;
    note_jump_in_forces();
    // Any pending burnout or node of this unit is void now (cut-off before its planned burnout).
    std::erase_if(time_events_, [&](const TimeEvent& e) {
      return (e.kind == Timed::burnout || e.kind == Timed::node) &&
             e.index == static_cast<int>(index);
    });
    FlightMode& mode = model_.mode;
    mode.power_on = std::any_of(model_.units.begin(), model_.units.end(),
                                [](const UnitRuntime& r) { return r.burning; });
    record(EventKind::burnout, u.unit.name(), t, x);
    result_.summary.burnouts.push_back(result_.events.back());
    if (u.unit.jettison_at_burnout()) {
      const double left = u.unit.propellant_mass() -
                          u.unit.propellant_consumed(u.cutoff_time_s - u.ignition_time_s);
      drop_mass(x, u.unit.dry_mass() + left, u.unit.name());
      u.attached = false;
      record(EventKind::booster_jettison, u.unit.name(), t, x, u.unit.dry_mass() + left);
    }
    // A stage separates once all its units have burnt out; the last stage stays.
    const int s = u.stage;
    const bool stage_done =
        std::all_of(model_.units.begin(), model_.units.end(), [&](const UnitRuntime& r) {
          return r.stage != s || (!std::isnan(r.ignition_time_s) && !r.burning);
        });
    const bool pending_ignition =
        std::any_of(time_events_.begin(), time_events_.end(), [&](const TimeEvent& e) {
          return e.kind == Timed::ignition &&
                 model_.units[static_cast<std::size_t>(e.index)].stage == s;
        });
    if (stage_done && !pending_ignition && s + 1 < static_cast<int>(mission_.vehicle.stages.size()))
      schedule(t + mission_.vehicle.stages[static_cast<std::size_t>(s)].separation_delay_s,
               Timed::separation, s);
  }

  void drop_mass(State& x, double dm, const std::string& what) {
    if (!(x[6] - dm > 0.0))
      throw DomainError("jettisoning '" + what + "' would leave no mass: check the masses");
    x[6] -= dm;
    note_jump_in_forces();
  }

  void jettison_fairing(double t, State& x) {
    drop_mass(x, mission_.vehicle.fairing.mass_kg, "fairing");
    model_.mode.fairing_attached = false;
    record(EventKind::fairing_jettison, "fairing", t, x, mission_.vehicle.fairing.mass_kg);
  }

  // Lift-off at the very start (thrust already above weight at ignition).
  void check_liftoff_at(double t, State& x) {
    lifted_off_checked_ = true;
    if (model_.mode.lifted_off || !mission_.launch) return;
    if (model_.rail_acceleration(t, x) > 0.0) {
      lift_off(t, x);
      x = current_after_action_;
    }
  }

  void lift_off(double t, const State& x) {
    model_.mode.lifted_off = true;
    note_jump_in_forces();
    arm(Switch::liftoff, false);
    // NOTE: the vehicle has not moved on the pad; the state is set to exactly that, dropping the
    // integration error of the planet's rotation carried in ICP.
    current_after_action_ =
        model_.from_relative(t, {model_.rail_origin_pcpf(), Vec3::Zero()}, x[6]);
    record(EventKind::liftoff, "", t, current_after_action_);
    arm(Switch::mach_one, true);
    arm(Switch::max_q, true);
    if (mission_.launch->rail_length_m > 0.0) {
      arm(Switch::rail_exit, true);
    } else {
      leave_rail(t, current_after_action_);
    }
  }

  void leave_rail(double t, const State& x) {
    model_.mode.on_rail = false;
    note_jump_in_forces();
    if (mission_.launch->rail_length_m > 0.0) {
      record(EventKind::rail_exit, "", t, x);
      result_.summary.rail_exit = result_.events.back().state;
    }
    on_free_flight();
  }

  // NOTE: from the first opening on, for the rest of the flight (a parachute is never released).
  void use_parachute_tolerances() {
    const IntegratorSettings& s = mission_.integrator;
    cartesian_.set_tolerances(s.parachute_absolute_tolerance, s.parachute_relative_tolerance);
    flight_path_.set_tolerances(s.parachute_absolute_tolerance, s.parachute_relative_tolerance);
  }

  // ---- switching functions ----------------------------------------------------------------
  struct Kinematics {
    double height_m;     ///< geodetic, above the ellipsoid
    double height_rate;  ///< m/s
  };

  // One instant (t, x) at which switching functions are evaluated. What they read there is worked
  // out once, by the first that needs it, and shared by the others: the height and height rate,
  // and the point's data (forces), which point()'s cache holds while its generation is the one
  // recorded here.
  // NOTE: in place of a look-up of the cache by (t, x) in every switching function, which compared
  // the state again for each armed event. With the step end's own acceleration in
  // dynamic_pressure_rate: a Calisto flight's instructions 1.021 M → 0.981 M (callgrind).
  struct Instant {
    double t;
    const State& x;
    long point_generation = -1;
    bool has_kinematics = false;
    Kinematics kinematics{};
  };

  double switching_function(const StateEvent& e, Instant& at) {
    const double t = at.t;
    const State& x = at.x;
    switch (e.kind) {
      case Switch::liftoff:
        return model_.rail_acceleration(t, x);
      case Switch::rail_exit: {
        const RelativeState rel = model_.to_relative(t, x);
        return (rel.r_pcpf_m - model_.rail_origin_pcpf()).dot(model_.rail_direction_pcpf()) -
               mission_.launch->rail_length_m;
      }
      case Switch::insertion:
        return insertion_function(x);
      case Switch::apogee:
        return kinematics(at).height_rate;
      case Switch::fairing_height:
        return kinematics(at).height_m - mission_.vehicle.fairing.value;
      case Switch::impact:
        return kinematics(at).height_m - model_.ground_height_m();
      case Switch::parachute_height:
        return kinematics(at).height_m - model_.ground_height_m() -
               mission_.vehicle.parachutes[static_cast<std::size_t>(e.index)].value;
      default:
        break;
    }
    const PointData& p = point(at);
    switch (e.kind) {
      case Switch::mach_one:
        return p.f.mach - 1.0;
      case Switch::max_q:
        return dynamic_pressure_rate(x, p);
      default:
        return 0.0;
    }
  }

  // The position r (m) and Earth-relative velocity v (m/s) in the axes the forces are built in:
  // PCPF on the rail, ICP off it (see PointData).
  void position_and_velocity(double t, const State& x, Vec3& r, Vec3& v) const {
    if (model_.mode.on_rail) {
      const RelativeState rel = model_.to_relative(t, x);
      r = rel.r_pcpf_m;
      v = rel.v_rel_pcpf_m_s;
    } else {
      r = Vec3(x[0], x[1], x[2]);
      v = model_.relative_velocity_icp(x);
    }
  }

  // Height and height rate, from the point's data where it is at hand (the point's cache, or a step
  // end's forces), else from the position and velocity alone: the switching functions of heights
  // and of apogee need no forces, which saves three quarters of each of their evaluations while an
  // event of theirs is located.
  const Kinematics& kinematics(Instant& at) {
    if (at.has_kinematics) return at.kinematics;
    at.has_kinematics = true;
    if (at.point_generation == cache_generation_ || (cache_.t == at.t && cache_.x == at.x) ||
        step_end_forces_at(at.t, at.x)) {
      const PointData& p = point(at);
      at.kinematics = {p.f.local.height_m, p.height_rate};
      return at.kinematics;
    }
    Vec3 r, v;
    position_and_velocity(at.t, at.x, r, v);
    const LocalVertical local = model_.geodesy().local_vertical(r);
    Vec3 e, n, up;
    model_.enu_axes(local, e, n, up);
    at.kinematics = {local.height_m, v.dot(up)};
    return at.kinematics;
  }

  // NOTE: off the rail the position, the Earth-relative velocity and the forces are in ICP axes,
  // built as the right-hand side builds them (exact: every model is axisymmetric about the spin
  // axis), so that a step's end point takes the forces its last evaluation built; on the rail they
  // are in PCPF axes. The switching functions read only what does not depend on the axes;
  // make_sample rotates what it reports.
  struct PointData {
    double t = std::numeric_limits<double>::quiet_NaN();
    State x{};
    Vec3 r_m = Vec3::Zero(), v_rel_m_s = Vec3::Zero();
    ForceSample f;
    double height_rate = 0.0;
    /// The right-hand side's inertial acceleration where the point is a step's end (off the
    /// rail), built from the same forces.
    bool has_inertial_acceleration = false;
    Vec3 a_icp_m_s2 = Vec3::Zero();
  };

  // NOTE: several switching functions share one force evaluation per point. The cache holds forces
  // of the current mode: it is dropped whenever an action may have changed the mode.
  /// Whether the last step's end is (t, x) with its forces kept (off the rail only).
  bool step_end_forces_at(double t, const State& x) const {
    return !model_.mode.on_rail && step_end_forces_.t == t && step_end_forces_.x == x;
  }

  const PointData& point(double t, const State& x) {
    if (cache_.t == t && cache_.x == x) return cache_;
    ++cache_generation_;
    cache_.t = t;
    cache_.x = x;
    position_and_velocity(t, x, cache_.r_m, cache_.v_rel_m_s);
    cache_.has_inertial_acceleration = step_end_forces_at(t, x);
    if (cache_.has_inertial_acceleration) {
      cache_.f = step_end_forces_.f;
      cache_.a_icp_m_s2 = step_end_forces_.a_icp_m_s2;
    } else {
      cache_.f = model_.forces(t, cache_.r_m, cache_.v_rel_m_s);
    }
    Vec3 e, n, up;
    model_.enu_axes(cache_.f.local, e, n, up);
    cache_.height_rate = cache_.v_rel_m_s.dot(up);
    return cache_;
  }

  const PointData& point(Instant& at) {
    if (at.point_generation != cache_generation_) {
      point(at.t, at.x);
      at.point_generation = cache_generation_;
    }
    return cache_;
  }

  // q̇ = ½ V² (dρ/dh) ḣ + ρ v_air · (a_rel − (dw/dh) ḣ), by the chain rule.
  double dynamic_pressure_rate(const State& x, const PointData& p) {
    const double h = p.f.local.height_m;
    const double dh = 0.5;
    // NOTE: the model's closed form where it has one (US 1976 below 86 km): two calls fewer at
    // every sub-sample, 5% of a Calisto flight.
    const double drho = std::isfinite(p.f.air.density_gradient_kg_m4)
                            ? p.f.air.density_gradient_kg_m4
                            : (mission_.atmosphere.at(h + dh).density_kg_m3 -
                               mission_.atmosphere.at(h - dh).density_kg_m3) /
                                  (2.0 * dh);
    // NOTE: at a step's end the right-hand side's own acceleration, from the same forces: the
    // gravitation is not evaluated again (bit for bit the same sum).
    Vec3 a_air = p.has_inertial_acceleration
                     ? model_.relative_from_inertial_acceleration(p.a_icp_m_s2, p.r_m, p.v_rel_m_s)
                     : model_.relative_acceleration(p.f, p.r_m, p.v_rel_m_s, x[6]);
    // NOTE: a uniform wind adds nothing here; its difference would cost two wind evaluations.
    if (!mission_.wind.is_uniform()) {
      const Vec2 dw = (mission_.wind.velocity_en(h + dh) - mission_.wind.velocity_en(h - dh)) /
                      (2.0 * dh) * p.height_rate;
      Vec3 e, n, up;
      model_.enu_axes(p.f.local, e, n, up);
      a_air -= dw.x() * e + dw.y() * n;
    }
    const double V = p.f.airspeed_m_s;
    return 0.5 * V * V * drho * p.height_rate +
           p.f.air.density_kg_m3 * p.f.v_air_pcpf_m_s.dot(a_air);
  }

  // Whether the maximum of q inside a sample interval of length h that ends at b (q̇(b) = q_dot_b
  // < 0) may lie above the largest q recorded.
  // NOTE: where q is concave between its maximum and b (as it is about a maximum, over the steps
  // the tolerances allow) the maximum lies below the tangent at b, q(b) + |q̇(b)| h; the factor 2
  // is a margin for what is not. Under a parachute q sits near m g/(C_D S) with q̇ ≈ 0 and its sign
  // changes with the integration noise: each would otherwise be located to 1e-10 s (Calisto: 14
  // locations, a seventh of the flight's force evaluations and 242 → 201 µs) and then dropped.
  bool may_exceed_recorded_q(const PointData& at_b, double q_dot_b, double h) const {
    return at_b.f.dynamic_pressure_Pa + 2.0 * std::abs(q_dot_b) * h > largest_recorded_q_Pa_;
  }

  double insertion_function(const State& x) const {
    const Vec3 r(x[0], x[1], x[2]), v(x[3], x[4], x[5]);
    const double mu = mission_.planet.gm_m3_s2, rn = r.norm();
    const double energy = 0.5 * v.squaredNorm() - mu / rn;
    const double a_eq = mission_.planet.equatorial_radius_m;
    if (mission_.end.insertion == InsertionTarget::specific_energy)
      return energy - mission_.end.insertion_value;
    const double h = r.cross(v).norm();
    const double e = std::sqrt(std::max(0.0, 1.0 + 2.0 * energy * h * h / (mu * mu)));
    const double p = h * h / mu;
    if (mission_.end.insertion == InsertionTarget::apoapsis_height) {
      if (e >= 1.0) return std::numeric_limits<double>::max();
      return p / (1.0 - e) - a_eq - mission_.end.insertion_value;
    }
    return p / (1.0 + e) - a_eq - mission_.end.insertion_value;
  }

  // ---- integration ------------------------------------------------------------------------
  bool use_flight_path() const {
    return mission_.formulation == Formulation::flight_path && !model_.mode.on_rail;
  }

  void invalidate_point_cache() {
    ++cache_generation_;
    cache_.t = std::numeric_limits<double>::quiet_NaN();
    step_end_forces_.t = std::numeric_limits<double>::quiet_NaN();
  }

  void integrate_segment(double& t, State& x) {
    ++result_.statistics.restarts;
    // NOTE: across a kink (a thrust-curve or steering node, or a change of stepper) the forces
    // are continuous: those at the restart point, already evaluated, still hold (the switching
    // functions' first evaluation costs none; 24 restarts in a Calisto flight).
    if (!only_kinks_since_last_segment_) invalidate_point_cache();
    if (use_flight_path()) {
      run_segment(flight_path_, FlightPathSystem{&model_, &result_.statistics.rhs_evaluations}, t,
                  x, true);
    } else {
      run_segment(cartesian_,
                  CartesianSystem{&model_, &result_.statistics.rhs_evaluations, &step_end_forces_},
                  t, x, false);
    }
  }

  template <class Integ, class Sys>
  void run_segment(Integ& integ, Sys sys, double& t, State& x, bool flight_path) {
    auto to_cart = [&](double tt, const State& xi) {
      return flight_path ? model_.flight_path_to_cartesian(tt, xi) : xi;
    };
    const StepperKind kind = settled_under_parachute_ ? mission_.integrator.parachute_stepper
                                                      : mission_.integrator.stepper;
    integ.initialize(sys, flight_path ? model_.cartesian_to_flight_path(t, x) : x, t,
                     only_kinks_since_last_segment_, kind);
    only_kinks_since_last_segment_ = true;
    Instant start{t, x};
    for (StateEvent& e : events_)
      if (e.armed) {
        const int s = sign_of(switching_function(e, start));
        if (s != 0) e.sign = s;
      }
    const double t_stop = next_time_event();
    State xi, xa;
    for (;;) {
      const long steps_before = integ.steps(), rejected_before = integ.rejected_steps();
      integ.step(t_stop);
      result_.statistics.steps += integ.steps() - steps_before;
      result_.statistics.rejected_steps += integ.rejected_steps() - rejected_before;
      if (result_.statistics.steps > mission_.integrator.max_steps)
        throw DomainError("the integration needed more than " +
                          std::to_string(mission_.integrator.max_steps) +
                          " steps at t = " + std::to_string(integ.current_time()) +
                          " s: a near-singular state or a tolerance too tight");
      const double t0 = integ.previous_time(), t1 = integ.current_time();
      const int n_sub = std::max(
          mission_.integrator.event_subdivisions,
          static_cast<int>(std::ceil((t1 - t0) / mission_.integrator.event_max_check_s - 1e-9)));
      double a = t0;
      for (int k = 1; k <= n_sub; ++k) {
        const double b = k == n_sub ? t1 : t0 + (t1 - t0) * k / n_sub;
        integ.state_at(b, xi);
        const State xb = to_cart(b, xi);
        Instant at_b{b, xb};
        // NOTE: each switching function is evaluated once per sub-sample, for detection and for
        // the sign kept for the next one. The sign of one that did not cross is kept at once, so
        // that the search below runs only where something crossed.
        bool crossed = false;
        for (std::size_t i = 0; i < events_.size(); ++i) {
          StateEvent& e = events_[i];
          if (!e.armed) {
            g_at_b_[i] = 0.0;
            continue;
          }
          g_at_b_[i] = switching_function(e, at_b);
          if (crosses(e, g_at_b_[i]))
            crossed = true;
          else if (const int sb = sign_of(g_at_b_[i]); sb != 0)
            e.sign = sb;
        }
        // Find, handle and consume the crossings inside [a, b] in time order.
        while (crossed) {
          int first = -1;
          double t_first = b;
          for (std::size_t i = 0; i < events_.size(); ++i) {
            StateEvent& e = events_[i];
            if (!e.armed || !crosses(e, g_at_b_[i])) continue;
            if (e.kind == Switch::max_q && !may_exceed_recorded_q(point(at_b), g_at_b_[i], b - a)) {
              e.sign = sign_of(g_at_b_[i]);  // consumed: not a maximum worth locating
              continue;
            }
            const double te = locate(integ, e, a, b, to_cart);
            if (first < 0 || te < t_first) {
              first = static_cast<int>(i);
              t_first = te;
            }
          }
          if (first < 0) break;
          integ.state_at(t_first, xa);
          const State xe = to_cart(t_first, xa);
          emit_outputs_until(
              t_first,
              [&](double ts, State& out) {
                integ.state_at(ts, xa);
                out = to_cart(ts, xa);
              },
              false);
          StateEvent& fired = events_[static_cast<std::size_t>(first)];
          fired.sign = -fired.sign;
          if (handle_state_event(fired, t_first, xe)) {
            t = t_first;
            x = xe;
            x = current_after_action_;
            return;
          }
        }
        if (crossed)
          for (std::size_t i = 0; i < events_.size(); ++i) {
            const int sg = sign_of(g_at_b_[i]);
            if (events_[i].armed && sg != 0) events_[i].sign = sg;
          }
        // NOTE: only now is b known to lie before any terminal or restarting event.
        track_extrema(b, point(at_b), xb[6]);
        a = b;
      }
      emit_outputs_until(
          t1,
          [&](double ts, State& out) {
            integ.state_at(ts, xa);
            out = to_cart(ts, xa);
          },
          true);
      if (t1 >= t_stop) {
        t = t_stop;
        x = to_cart(t1, integ.current_state());
        return;
      }
      if (switch_to_stiff_stepper(integ, t1, to_cart(t1, integ.current_state()))) {
        // NOTE: a change of stepper, not of the forces: the step carries over.
        t = t1;
        x = to_cart(t1, integ.current_state());
        return;
      }
    }
  }

  // Under a parachute the flight goes on with the parachute stepper (ROS34PW2) once that steps
  // kStiffStepFactor times further than the explicit one, tested every kStiffTestInterval steps
  // while the explicit step nears its stability limit.
  // NOTE: a vehicle near its terminal speed V_t relaxes at λ = 2D/(mV) ≈ 2g/V_t, which caps an
  // explicit method's step near 3.3/λ whatever the tolerance (0.6 s under Calisto's main
  // parachute), not an L-stable one's. The opening transient, smooth but fast, is better followed
  // by the 5th-order explicit method: the 3rd-order ROS34PW2 would need many small steps there.
  template <class Integ>
  bool switch_to_stiff_stepper(Integ& integ, double t, const State& x) {
    if (settled_under_parachute_ || model_.mode.parachute_cd_area_m2 <= 0.0 ||
        mission_.integrator.parachute_stepper == mission_.integrator.stepper ||
        ++steps_since_stiff_test_ < kStiffTestInterval)
      return false;
    const PointData& p = point(t, x);
    if (!(p.f.airspeed_m_s > 0.0)) return false;
    const double relaxation_rate = 2.0 * p.f.drag_N / (x[6] * p.f.airspeed_m_s);
    if ((t - integ.previous_time()) * relaxation_rate < kStabilityLimitedStep) return false;
    steps_since_stiff_test_ = 0;
    settled_under_parachute_ = integ.stiff_step_accepted(kStiffStepFactor);
    return settled_under_parachute_;
  }

  template <class Integ, class ToCart>
  double locate(Integ& integ, const StateEvent& e, double a, double b, ToCart&& to_cart) {
    State xi;
    auto g_at = [&](double t) {
      integ.state_at(t, xi);
      const State x = to_cart(t, xi);
      Instant at{t, x};
      return switching_function(e, at);
    };
    double ga = g_at(a);
    double gb = g_at(b);
    if (sign_of(ga) == sign_of(gb)) return b;  // NOTE: crossing seen at a sub-sample; keep b
    int side = 0;
    const double tol = mission_.integrator.event_time_tolerance_s;
    for (int it = 0; it < 200 && b - a > tol; ++it) {
      // Illinois: regula falsi that halves the stale end's weight.
      double c = (a * gb - b * ga) / (gb - ga);
      // NOTE: kept half the tolerance inside the bracket (Brent's minimum step). Once one end
      // lies on the root to within rounding, the secant point rounds onto that end; stepping
      // tol/2 inside closes the bracket at once, where bisection took log2((b − a)/tol) steps
      // (15 of the 20 that located a Calisto apogee).
      c = std::isnan(c) ? 0.5 * (a + b) : std::clamp(c, a + 0.5 * tol, b - 0.5 * tol);
      const double gc = g_at(c);
      if (sign_of(gc) == sign_of(gb)) {
        b = c;
        gb = gc;
        if (side == -1) ga *= 0.5;
        side = -1;
      } else {
        a = c;
        ga = gc;
        if (side == +1) gb *= 0.5;
        side = +1;
      }
      if (gc == 0.0) return c;
    }
    return b;  // the first instant on the far side of the crossing
  }

  /// Returns true when the integration must restart at the event (mode or schedule changed).
  bool handle_state_event(const StateEvent& e, double t, const State& x) {
    current_after_action_ = x;
    switch (e.kind) {
      case Switch::liftoff:
        lift_off(t, x);
        return true;
      case Switch::rail_exit:
        arm(Switch::rail_exit, false);
        leave_rail(t, x);
        return true;
      case Switch::mach_one:
        record(EventKind::mach_one, "", t, x);
        return false;
      case Switch::max_q: {
        // NOTE: only a maximum above every earlier one: under a parachute q sits at m g/(C_D S)
        // with q̇ ≈ 0, and integration noise would make each sign change of q̇ a "maximum".
        const double q = point(t, x).f.dynamic_pressure_Pa;
        if (q > largest_recorded_q_Pa_) {
          largest_recorded_q_Pa_ = q;
          record(EventKind::max_dynamic_pressure, "", t, x);
        }
        return false;
      }
      case Switch::apogee: {
        record(EventKind::apogee, "", t, x);
        // NOTE: apogee stays armed (an orbit has one per revolution); parachutes use the first.
        const bool first = !result_.summary.apogee.has_value();
        if (first) result_.summary.apogee = result_.events.back().state;
        bool restart = false;
        for (std::size_t i = 0; i < mission_.vehicle.parachutes.size(); ++i) {
          const auto& p = mission_.vehicle.parachutes[i];
          if (!first) break;
          if (p.trigger == ParachuteTrigger::apogee) {
            schedule(t, Timed::parachute_trigger, static_cast<int>(i));
            restart = true;
          } else if (p.trigger == ParachuteTrigger::descending_height_above_ground) {
            arm(Switch::parachute_height, true, static_cast<int>(i));
            restart = true;
          }
        }
        if (mission_.end.stop_at_apogee) {
          terminate("apogee", t, x);
          return true;
        }
        return restart;
      }
      case Switch::parachute_height:
        arm(Switch::parachute_height, false, e.index);
        schedule(t, Timed::parachute_trigger, e.index);
        return true;
      case Switch::fairing_height:
        arm(Switch::fairing_height, false);
        if (model_.mode.fairing_attached) jettison_fairing(t, current_after_action_);
        return true;
      case Switch::impact:
        record(EventKind::impact, "", t, x);
        result_.summary.impact = result_.events.back().state;
        arm(Switch::impact, false);
        if (mission_.end.stop_at_impact) {
          terminate("impact", t, x);
          return true;
        }
        return false;
      case Switch::insertion:
        arm(Switch::insertion, false);
        for (std::size_t u = 0; u < model_.units.size(); ++u)
          if (model_.units[u].burning) cut_off(u, t, current_after_action_);
        record(EventKind::orbit_insertion, "", t, current_after_action_);
        if (mission_.end.stop_at_insertion) terminate("orbit insertion", t, current_after_action_);
        return true;
    }
    return false;
  }

  void terminate(const char* why, double t, const State&) {
    done_ = true;
    result_.summary.termination = why;
    result_.summary.final_time_s = t;
  }

  // ---- outputs ----------------------------------------------------------------------------
  template <class StateAt>
  void emit_outputs_until(double t_end, StateAt&& state_at, bool inclusive) {
    const double dt = mission_.output.interval_s;
    if (!(dt > 0.0)) return;
    State xs;
    for (;;) {
      const double ts = next_output_index_ * dt;
      if (ts > t_end || (!inclusive && ts == t_end)) return;
      state_at(ts, xs);
      const Sample sample = make_sample(ts, xs);
      track_extrema(ts, point(ts, xs), xs[6]);  // NOTE: make_sample has just evaluated the point
      emit(sample);
      ++next_output_index_;
    }
  }

  void emit(const Sample& s) {
    if (sink_) {
      sink_->on_sample(s);
    } else if (mission_.output.record_trajectory) {
      result_.trajectory.push_back(s);
    }
  }

  void record(EventKind kind, const std::string& label, double t, const State& x,
              double jettisoned_kg = 0.0) {
    invalidate_point_cache();  // an event's action may have changed the mode
    if (mission_.output.record_events || builds_summary(kind))
      result_.events.push_back({kind, label, make_sample(t, x), jettisoned_kg});
    track_extrema(t, point(t, x), x[6]);
    switch_steering_on(kind, t, x);
  }

  /// The events whose states the summary keeps (see OutputSettings::record_events).
  static bool builds_summary(EventKind kind) {
    return kind == EventKind::rail_exit || kind == EventKind::burnout ||
           kind == EventKind::apogee || kind == EventKind::impact;
  }

  // NOTE: maxima are also updated at every event sub-sample from the forces already evaluated
  // there, so they are resolved to the integrator's steps, not only to the output interval.
  void track_extrema(double t, const PointData& p, double mass) {
    Summary& m = result_.summary;
    const double h = p.f.local.height_m;
    auto update = [&](Extremum& e, double v) {
      if (v > e.value) e = {v, t, h};
    };
    update(m.max_speed_m_s, p.v_rel_m_s.norm());
    update(m.max_mach, p.f.mach);
    update(m.max_dynamic_pressure_Pa, p.f.dynamic_pressure_Pa);
    update(m.max_acceleration_g, p.f.force_pcpf_N.norm() / mass / kStandardGravity);
  }

  /// Enters the next steering phase when the event just recorded is the one that starts it.
  /// NOTE: every such event already restarts the integration, so the switch is never stepped over.
  void switch_steering_on(EventKind kind, double t, const State& x) {
    const std::size_t next = static_cast<std::size_t>(model_.mode.steering_phase) + 1;
    if (next >= mission_.steering.phases.size()) return;
    const SteeringTrigger trigger = mission_.steering.phases[next].start_trigger;
    const bool starts =
        (trigger == SteeringTrigger::liftoff && kind == EventKind::liftoff) ||
        (trigger == SteeringTrigger::rail_exit && kind == EventKind::rail_exit) ||
        (trigger == SteeringTrigger::burnout && kind == EventKind::burnout) ||
        (trigger == SteeringTrigger::stage_separation && kind == EventKind::stage_separation);
    if (!starts) return;
    model_.mode.steering_phase = static_cast<int>(next);
    note_jump_in_forces();
    record(EventKind::steering_switch, std::to_string(next), t, x);
  }

  Sample make_sample(double t, const State& x) {
    Sample s;
    const PointData& p = point(t, x);
    const RelativeState rel = model_.to_relative(t, x);
    s.time_s = t;
    s.stage = model_.mode.stage;
    s.r_icp_m = Vec3(x[0], x[1], x[2]);
    s.v_icp_m_s = Vec3(x[3], x[4], x[5]);
    s.r_pcpf_m = rel.r_pcpf_m;
    s.v_rel_pcpf_m_s = rel.v_rel_pcpf_m_s;
    s.mass_kg = x[6];
    // NOTE: p's axes are ICP's off the rail, whose longitudes are not the Earth's: the geodetic
    // position is that of the PCPF one.
    const LocalVertical local = model_.geodesy().local_vertical(rel.r_pcpf_m);
    const Geodetic g =
        mission_.planet.is_flat() ? model_.geodesy().to_geodetic(rel.r_pcpf_m) : local.geodetic();
    s.geodetic_latitude_rad = g.latitude_rad;
    s.longitude_rad = g.longitude_rad;
    s.height_m = g.height_m;
    s.height_above_launch_m = g.height_m - launch_height_;
    s.height_rate_m_s = p.height_rate;
    const SphericalPosition sp = to_spherical(rel.r_pcpf_m);
    s.radius_m = sp.radius_m;
    s.geocentric_latitude_rad = sp.geocentric_latitude_rad;
    const Vec3 v_lvlh =
        mission_.planet.is_flat()
            ? Vec3(rel.v_rel_pcpf_m_s.z(), rel.v_rel_pcpf_m_s.x(), rel.v_rel_pcpf_m_s.y())
            : Vec3(C_lvlh_pcpf(sp.geocentric_latitude_rad, sp.longitude_rad) * rel.v_rel_pcpf_m_s);
    s.speed_m_s = v_lvlh.norm();
    s.azimuth_rad = std::atan2(v_lvlh.y(), v_lvlh.z());
    s.flight_path_angle_rad = std::atan2(v_lvlh.x(), std::hypot(v_lvlh.y(), v_lvlh.z()));
    Vec3 e, n, up;
    model_.enu_axes(local, e, n, up);
    s.v_rel_ned_m_s =
        Vec3(rel.v_rel_pcpf_m_s.dot(n), rel.v_rel_pcpf_m_s.dot(e), -rel.v_rel_pcpf_m_s.dot(up));
    s.airspeed_m_s = p.f.airspeed_m_s;
    s.inertial_speed_m_s = s.v_icp_m_s.norm();
    s.mach = p.f.mach;
    s.dynamic_pressure_Pa = p.f.dynamic_pressure_Pa;
    s.density_kg_m3 = p.f.air.density_kg_m3;
    s.pressure_Pa = p.f.air.pressure_Pa;
    s.temperature_K = p.f.air.temperature_K;
    s.thrust_N = p.f.thrust_N;
    s.drag_N = p.f.drag_N;
    s.lift_N = p.f.lift_N;
    s.acceleration_g = p.f.force_pcpf_N.norm() / x[6] / kStandardGravity;
    if (mission_.planet.is_flat()) {
      const Vec3 r0 = model_.geodesy().to_pcpf(launch_point_);
      s.downrange_m = std::hypot(rel.r_pcpf_m.x() - r0.x(), rel.r_pcpf_m.y() - r0.y());
    } else {
      s.downrange_m = geodesic_from_launch(g).distance_m;
    }
    return s;
  }

  struct GeodesicFromLaunch {
    Geodetic to{std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0};
    double distance_m = 0.0;   ///< on the ellipsoid
    double azimuth_rad = 0.0;  ///< at the launch point, clockwise from north
  };

  /// The geodesic from the launch point to g (latitude and longitude; an ellipsoidal planet).
  /// NOTE: events often come in pairs at one point (a burnout and its separation, apogee and a
  /// parachute's trigger), and the impact's is asked again for its bearing: the inverse problem,
  /// half of a sample's cost, is solved once per point.
  const GeodesicFromLaunch& geodesic_from_launch(const Geodetic& g) {
    if (!(g.latitude_rad == last_geodesic_.to.latitude_rad &&
          g.longitude_rad == last_geodesic_.to.longitude_rad)) {
      double azimuth_at_end_deg, azimuth_deg;
      last_geodesic_.to = g;
      geodesic_.Inverse(launch_point_.latitude_rad * kRadToDeg,
                        launch_point_.longitude_rad * kRadToDeg, g.latitude_rad * kRadToDeg,
                        g.longitude_rad * kRadToDeg, last_geodesic_.distance_m, azimuth_deg,
                        azimuth_at_end_deg);
      last_geodesic_.azimuth_rad = azimuth_deg * kDegToRad;
    }
    return last_geodesic_;
  }

  void finish(double t, const State& x) {
    Summary& m = result_.summary;
    if (m.termination.empty()) terminate("end time", t, x);
    if (m.impact) {
      if (mission_.planet.is_flat()) {
        const Vec3 r0 = model_.geodesy().to_pcpf(launch_point_);
        m.impact_bearing_rad =
            std::atan2(m.impact->r_pcpf_m.x() - r0.x(), m.impact->r_pcpf_m.y() - r0.y());
      } else {
        m.impact_bearing_rad =
            geodesic_from_launch({m.impact->geodetic_latitude_rad, m.impact->longitude_rad, 0.0})
                .azimuth_rad;
      }
    } else if (!mission_.planet.is_flat() && mission_.planet.gm_m3_s2 > 0.0 &&
               Vec3(x[0], x[1], x[2]).cross(Vec3(x[3], x[4], x[5])).norm() >
                   1e-9 * Vec3(x[0], x[1], x[2]).norm() * Vec3(x[3], x[4], x[5]).norm()) {
      // NOTE: a radial trajectory (a drop from rest over a non-rotating planet) has no orbit plane.
      const OrbitalElements el = elements_from_state(Vec3(x[0], x[1], x[2]), Vec3(x[3], x[4], x[5]),
                                                     mission_.planet.gm_m3_s2);
      // NOTE: a flight that ends on its clock while still falling (a drop, a cannonball) has an
      // osculating conic that dives into the planet; only a periapsis above the polar radius (or
      // an insertion) makes it an orbit worth reporting.
      const bool inserted = m.termination == "orbit insertion";
      if (inserted || el.periapsis_radius_m > mission_.planet.polar_radius_m()) {
        m.orbit = el;
        m.orbit_periapsis_height_m = el.periapsis_radius_m - mission_.planet.equatorial_radius_m;
        m.orbit_apoapsis_height_m = el.apoapsis_radius_m - mission_.planet.equatorial_radius_m;
      }
    }
  }

  // NOTE: the caller's, which outlives the runner (simulate() holds both); a copy cost a Monte
  // Carlo sample 20 allocations.
  const MissionSettings& mission_;
  FlightModel model_;
  SampleSink* sink_;
  Integrator<CartesianSystem> cartesian_;
  Integrator<FlightPathSystem> flight_path_;
  GeographicLib::Geodesic geodesic_;
  GeodesicFromLaunch last_geodesic_;  ///< the last one solved
  Geodetic launch_point_;
  double launch_height_ = 0.0;
  std::vector<StateEvent> events_;
  std::vector<double> g_at_b_;  ///< switching functions at the current sub-sample
  std::vector<TimeEvent> time_events_;
  PointData cache_;
  long cache_generation_ = 0;  ///< changes whenever cache_ is refilled or dropped
  StepEndForces step_end_forces_;
  State current_after_action_{};
  FlightResult result_;
  long next_output_index_ = 0;
  bool done_ = false;
  /// True while no action since the last segment began has changed the forces or the state
  /// discontinuously (see note_jump_in_forces).
  bool only_kinks_since_last_segment_ = false;
  static constexpr int kSteeringNode = -1;  ///< the index of a steering table's node event
  bool settled_under_parachute_ = false;
  double largest_recorded_q_Pa_ = 0.0;
  int steps_since_stiff_test_ = 0;
  static constexpr int kStiffTestInterval = 4;
  static constexpr double kStiffStepFactor = 3.0;
  /// h λ above which the explicit step is taken to be near its stability limit (DOPRI5: 3.3).
  /// NOTE: from 1.5 rather than 1 the trials that fail while the opening transient still sets the
  /// step are not made (Calisto 748 → 719 evaluations, the VSB-30 1539 → 1522, same landings, with
  /// the parachute tolerances at 1e-5).
  static constexpr double kStabilityLimitedStep = 1.5;
  bool lifted_off_checked_ = false;
};

}  // namespace

FlightResult simulate(const MissionSettings& mission, SampleSink* sink) {
  FlightRunner runner(mission, sink);
  return runner.run();
}

}  // namespace ascent
