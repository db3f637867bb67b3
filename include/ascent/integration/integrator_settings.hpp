// The integrator's settings: which stepper, its tolerances and steps, and how events are sampled
// and located. Plain settings, filled from a mission file's [integration] table.
#pragma once

namespace ascent {

enum class StepperKind {
  dopri5,    ///< Dormand–Prince 5(4), native dense output (default)
  dop853,    ///< Dormand–Prince 8(5,3) of Hairer, Nørsett & Wanner, 7th-order dense output
  rk4,       ///< classical fixed-step Runge–Kutta 4, for comparison with simple tools
  ros34pw2,  ///< Rosenbrock-W 3(2) of Rang & Angermann, L-stable, for stiff phases
};

struct IntegratorSettings {
  StepperKind stepper = StepperKind::dopri5;
  /// The stepper while a parachute is open. NOTE: at terminal speed V_t the vehicle relaxes at
  /// the rate 2g/V_t (4 /s under Calisto's main parachute), which caps an explicit method's step
  /// near 3.3/λ whatever the tolerance; the L-stable ROS34PW2 steps by accuracy alone
  /// (docs/performance.md).
  StepperKind parachute_stepper = StepperKind::ros34pw2;
  /// NOTE: 1e-7 is the loosest tolerance that keeps Calisto's apogee within 1 cm of a 1e-13
  /// reference (measured: 5.6 mm; 1.5 cm at 1e-6) and the launcher's semi-major axis within 10 m
  /// (0.2 m) (docs/performance.md).
  double relative_tolerance = 1e-7;
  double absolute_tolerance = 1e-7;  ///< on metres, m/s and kg alike
  /// The tolerances from the first parachute's opening on, whatever the stepper.
  /// NOTE: the impact point is asked to within 1 m, the apogee to within 1 cm. The impact error
  /// grows with the tolerance under the parachutes (Calisto: 1.1 mm at 1e-5, 6.5 mm at 1e-4,
  /// 3.8 cm at 1e-3, 16 cm at 3e-3; the VSB-30 0.52–0.64 m, most of it its ascent's error): 1e-3
  /// is the loosest tested that keeps a margin of ten on the criterion, and needs 45% fewer
  /// evaluations of Calisto's whole flight than 1e-7 (1024 → 563; docs/performance.md).
  double parachute_relative_tolerance = 1e-3;
  double parachute_absolute_tolerance = 1e-3;  ///< on metres, m/s and kg alike
  /// The first step after a start or a jump in the forces; 0: chosen from the state and its
  /// derivatives (Hairer, Nørsett & Wanner's starting-step algorithm).
  double initial_step_s = 0.0;
  /// NOTE: events are still sampled every event_max_check_s within a long step, and every
  /// discontinuity in time is landed on, so this only caps what the error control allows: at 30 s
  /// (against 10 s) Calisto needs 563 evaluations instead of 643, the VSB-30 1305 instead of 1523
  /// and the launcher 692 instead of 788, and the results move by 0.7 mm (Calisto's impact point),
  /// 2.8 mm (the VSB-30's apogee) and 1.0 mm (the launcher's).
  double max_step_s = 30.0;
  double fixed_step_s = 0.01;  ///< rk4 only
  /// Sub-intervals per step in which every switching function is sampled, so that an event that
  /// starts and ends inside one step is still seen; steps longer than event_max_check_s are cut
  /// into as many more as that needs.
  int event_subdivisions = 1;
  /// Every switching function is sampled at least this often (Orekit's maxCheck): a crossing there
  /// and back within a shorter time may be missed.
  /// NOTE: a time, not a count per step, because the steps range from milliseconds (ignition) to
  /// 30 s (under a parachute, in a coast). Steps longer than this come only where the error
  /// control finds the motion slow and smooth; 5 s still finds the 10.6 s excursion of the
  /// short-event test inside its 20 s step, and costs Calisto 12% less than 2 s did (whose
  /// sub-samples were the parachute descent's largest cost after the right-hand side).
  double event_max_check_s = 5.0;
  double event_time_tolerance_s = 1e-10;
  /// A flight that needs more steps than this stops with an error instead of running on (a
  /// near-singular state, a tolerance below what double precision can give).
  long max_steps = 10'000'000;
};

}  // namespace ascent
