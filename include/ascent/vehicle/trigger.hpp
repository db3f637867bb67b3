// What sets off an action of a flight's sequence: a stage's ignition or separation, a fairing's
// jettison, a parachute's deployment, the start of a steering phase, the end of the flight.
//
// A trigger is a time since launch, an event of the flight (lift-off, rail exit, apogee, the
// ignition or burnout of a unit, the separation of a stage, each by name or any), or a condition: a
// quantity of the flight crossing a value upwards or downwards. The action follows its trigger
// after delay_s. Conditions are located like every switching function, to the event tolerance on
// the integrator's dense output (simulation/event_detector.hpp); a condition reads the state as it
// is when the action is pending, so one already past its value when armed fires only at its next
// crossing in its direction.
#pragma once

#include <string>

namespace ascent {

enum class TriggerKind {
  time,                    ///< value: seconds since launch
  liftoff,                 ///< the vehicle leaves the pad (thrust above weight along the rail)
  rail_exit,               ///< the vehicle leaves the rail
  apogee,                  ///< the first apogee (height rate through zero, decreasing)
  ignition,                ///< a unit's ignition (name: the unit; empty: any unit)
  burnout,                 ///< a unit's burnout (name: the unit; empty: any unit)
  stage_separation,        ///< a stage's separation (name: the stage; empty: any stage)
  height_above_ground,     ///< value: m above the ground (the launch site's height)
  height_above_ellipsoid,  ///< value: m above the reference ellipsoid
  mach,                    ///< value: Mach number
  dynamic_pressure,        ///< value: Pa
  speed,                   ///< value: Earth-relative speed, m/s
  flight_path_angle,       ///< value: rad, elevation of the Earth-relative velocity
};

/// The direction a condition is crossed in.
enum class Crossing { up, down };

struct Trigger {
  TriggerKind kind = TriggerKind::time;
  double value = 0.0;  ///< SI: s, m, Pa, m/s or rad (see TriggerKind)
  Crossing crossing = Crossing::up;
  std::string name;  ///< burnout, stage_separation: the unit or stage; empty: any
  double delay_s = 0.0;
  /// A condition's largest check interval (s; 0: the mission's event_max_check_s): how often it
  /// is sampled at least, so a shorter excursion through its value may go unseen.
  double max_check_s = 0.0;

  static Trigger at_time(double t_s) {
    return {TriggerKind::time, t_s, Crossing::up, {}, 0.0, 0.0};
  }
  static Trigger on(TriggerKind kind, std::string name = {}, double delay_s = 0.0) {
    return {kind, 0.0, Crossing::up, std::move(name), delay_s, 0.0};
  }
  static Trigger when(TriggerKind kind, double value, Crossing crossing, double delay_s = 0.0) {
    return {kind, value, crossing, {}, delay_s, 0.0};
  }
  bool operator==(const Trigger&) const = default;
  /// Whether the trigger is a condition on the flight's state (a switching function).
  bool is_condition() const { return kind >= TriggerKind::height_above_ground; }
  /// Whether the trigger is an event of the flight's own sequence.
  bool is_flight_event() const { return kind != TriggerKind::time && !is_condition(); }
};

/// The mission-file name of a trigger kind ("height_above_ground_m", "apogee", …).
const char* trigger_key(TriggerKind kind);

}  // namespace ascent
