// Everything one flight needs, as plain settings: planet and environment models, vehicle, steering,
// the start, integration settings, end conditions and output. Filled by the mission-file reader (or
// by code), turned into runtime models by the simulation.
#pragma once

#include <limits>
#include <optional>
#include <string>

#include "ascent/environment/atmosphere.hpp"
#include "ascent/environment/frames.hpp"
#include "ascent/environment/gravitation.hpp"
#include "ascent/environment/planet.hpp"
#include "ascent/environment/wind.hpp"
#include "ascent/guidance/steering.hpp"
#include "ascent/vehicle/vehicle.hpp"

namespace ascent {

/// A launch from a rail (or tower) fixed to the planet. The vehicle sits at `site` and moves only
/// along the rail, never back down it, until it has travelled `rail_length_m`.
struct LaunchSite {
  Geodetic site;                          ///< geodetic position of the vehicle at rest
  double rail_length_m = 0.0;             ///< 0: free as soon as it lifts off
  double rail_elevation_rad = 0.5 * kPi;  ///< above the local geodetic horizon
  double rail_azimuth_rad = 0.0;          ///< from north towards east
};

/// A start in free flight: a geodetic position with an Earth-relative velocity in local
/// North-East-Down axes, or (inertial = true) an ICP position and velocity at t = 0.
struct FreeStart {
  Geodetic position;
  Vec3 v_rel_ned_m_s = Vec3::Zero();  ///< Earth-relative, local North-East-Down axes
  bool inertial = false;
  Vec3 r_icp_m = Vec3::Zero();
  Vec3 v_icp_m_s = Vec3::Zero();
  double ground_height_m = 0.0;  ///< impact height above the ellipsoid
};

enum class Formulation {
  cartesian,    ///< position and velocity in ICP (primary; no singularities)
  flight_path,  ///< seed 1 eqs. 31–36 in (r, l, δ, v, A, φ); singular at v = 0 and φ = ±90°
};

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

enum class InsertionTarget { none, specific_energy, apoapsis_height, periapsis_height };

struct EndConditions {
  double max_time_s = 1e5;  ///< since launch
  bool stop_at_impact = true;
  bool stop_at_apogee = false;
  /// Orbit insertion: cut off all engines when the osculating orbit reaches the target (a value in
  /// J/kg for energy, metres above the equatorial radius for apsis heights).
  InsertionTarget insertion = InsertionTarget::none;
  double insertion_value = 0.0;
  bool stop_at_insertion = true;
  /// Ends the flight when it fires (after its delay), whatever else is armed.
  std::optional<Trigger> trigger;
};

struct OutputSettings {
  double interval_s = 0.1;  ///< ≤ 0: events only
  bool record_trajectory = true;
  /// false: FlightResult::events holds only the events the summary is built from (rail exit,
  /// burnouts, apogee, impact); the others are still located and acted on, and the maxima still
  /// see their states. NOTE: a Monte Carlo study needs no more, and a full record costs each
  /// event a sample and its geodesic (3% of a Calisto flight).
  bool record_events = true;
};

struct MissionSettings {
  std::string name = "mission";
  Planet planet = earth_wgs84();
  GravitationKind gravitation = GravitationKind::zonal;
  Atmosphere atmosphere;
  Wind wind;
  VehicleSettings vehicle;
  SteeringSettings steering;
  GuidanceSettings guidance;
  std::optional<LaunchSite> launch;  ///< exactly one of launch and free_start
  std::optional<FreeStart> free_start;
  Formulation formulation = Formulation::cartesian;
  IntegratorSettings integrator;
  EndConditions end;
  OutputSettings output;
};

}  // namespace ascent
