// Missions built through the library API for the tests and benchmarks (the mission-file reader
// builds the same from examples/*.toml).
#pragma once

#include <cmath>
#include <string>

#include "ascent/io/csv.hpp"
#include "ascent/io/rasp_eng.hpp"
#include "ascent/mission/mission.hpp"

namespace ascent::test_missions {

inline std::string examples_data(const std::string& name) {
  return std::string(ASCENT_EXAMPLES_DIR) + "/data/" + name;
}

inline LinearTable drag_curve(const std::string& file) {
  const io::NumericTable t = io::read_numeric_csv(file, {"mach", "cd"}, io::HeaderMode::optional);
  std::vector<double> mach, cd;
  for (const auto& row : t.rows) {
    mach.push_back(row[0]);
    cd.push_back(row[1]);
  }
  return LinearTable(mach, cd, "drag curve");
}

/// Calisto (RocketPy's example rocket, shared/reference/calisto/README.md): Cesaroni M1670, point
/// mass, standard atmosphere, no wind, rail 5.2 m at 85° heading north, drogue at apogee, main at
/// 800 m above ground, both with 1.5 s lag.
inline MissionSettings calisto() {
  MissionSettings m;
  m.name = "calisto";
  m.planet = earth_wgs84();
  m.gravitation = GravitationKind::zonal;
  m.atmosphere = Atmosphere(Us1976Atmosphere{});
  m.launch = LaunchSite{
      {32.990254 * kDegToRad, -106.974998 * kDegToRad, 1400.0}, 5.2, 85.0 * kDegToRad, 0.0};
  const io::RaspMotor motor = io::read_rasp_eng(examples_data("Cesaroni_M1670.eng"));
  SolidMotorSettings solid;
  solid.thrust_curve_N = LinearTable(motor.time_s, motor.thrust_N, "thrust curve");
  solid.propellant_mass_kg = 2.955912;
  solid.dry_mass_kg = 1.815;
  StageSettings stage;
  stage.name = "calisto";
  stage.structure_mass_kg = 14.426;
  stage.units.push_back({"M1670", solid});
  stage.aerodynamics.reference_area_m2 = kPi * 0.0635 * 0.0635;
  stage.aerodynamics.cd_power_off = drag_curve(examples_data("calisto_drag_curve.csv"));
  m.vehicle.name = "calisto";
  m.vehicle.stages.push_back(stage);
  m.vehicle.parachutes.push_back({"drogue", 1.0, Trigger::on(TriggerKind::apogee), 1.5, "", true});
  m.vehicle.parachutes.push_back(
      {"main", 10.0, Trigger::when(TriggerKind::height_above_ground, 800.0, Crossing::down), 1.5,
       "", true});
  return m;
}

/// A coast in low Earth orbit for `orbits` revolutions: an inert 1000 kg body started in ICP on a
/// circular orbit 400 km above the equatorial radius, 51.6° inclined, in vacuum about the WGS-84
/// Earth with J2 (zonal); samples every 10 s; the default integrator settings otherwise.
inline MissionSettings leo_coast(double orbits) {
  MissionSettings m;
  m.name = "leo_coast";
  m.planet = earth_wgs84();
  m.gravitation = GravitationKind::zonal;
  m.atmosphere = Atmosphere(VacuumAtmosphere{});
  const double r = m.planet.equatorial_radius_m + 400e3, mu = m.planet.gm_m3_s2;
  const double v = std::sqrt(mu / r), inclination = 51.6 * kDegToRad;
  FreeStart start;
  start.inertial = true;
  start.r_icp_m = Vec3(r, 0.0, 0.0);
  start.v_icp_m_s = Vec3(0.0, v * std::cos(inclination), v * std::sin(inclination));
  m.free_start = start;
  StageSettings body;
  body.name = "body";
  body.structure_mass_kg = 1000.0;
  m.vehicle.name = "body";
  m.vehicle.stages.push_back(body);
  m.end.max_time_s = orbits * 2.0 * kPi * std::sqrt(r * r * r / mu);
  m.output.interval_s = 10.0;
  return m;
}

/// One tolerance, relative and absolute, for the whole flight: the ascent's and the parachutes'.
inline void set_tolerances_everywhere(IntegratorSettings& s, double tolerance) {
  s.relative_tolerance = s.absolute_tolerance = tolerance;
  s.parachute_relative_tolerance = s.parachute_absolute_tolerance = tolerance;
}

}  // namespace ascent::test_missions
