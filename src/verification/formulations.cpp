// Cross-check of seed 1's flight-path equations (eqs. 31–36, eq. 31's centrifugal sign derived from
// eq. 28) against the Cartesian formulation: the same vehicle, flown by both, must give the same
// trajectory. A sign error in any Coriolis, centrifugal or transport term shows up here as metres.
#include <algorithm>
#include <cmath>

#include "ascent/simulation/simulation.hpp"
#include "ascent/verification/suite.hpp"

namespace ascent::verification {

MissionSettings powered_then_coasting_mission(Formulation formulation) {
  MissionSettings m;
  m.name = "cross-check";
  m.planet = earth_wgs84();
  m.gravitation = GravitationKind::zonal;
  m.atmosphere = Atmosphere(Us1976Atmosphere{});
  m.wind = Wind(ConstantWind{12.0, 250.0 * kDegToRad});
  m.formulation = formulation;
  FreeStart f;
  f.position = {-23.5 * kDegToRad, -46.6 * kDegToRad, 2000.0};
  // Seed variables v = 250 m/s, A = 70°, φ = 65° converted to NED.
  const double v = 250.0, A = 70.0 * kDegToRad, phi = 65.0 * kDegToRad;
  f.v_rel_ned_m_s =
      Vec3(v * std::cos(phi) * std::cos(A), v * std::cos(phi) * std::sin(A), -v * std::sin(phi));
  m.free_start = f;
  LiquidEngineSettings e;
  e.vacuum_thrust_N = 60e3;
  e.vacuum_isp_s = 290.0;
  e.nozzle_exit_area_m2 = 0.15;
  e.propellant_mass_kg = 2200.0;
  e.dry_mass_kg = 120.0;
  e.throttle = LinearTable({0.0, 40.0, 60.0}, {1.0, 1.0, 0.8});
  StageSettings s;
  s.structure_mass_kg = 500.0;
  s.units.push_back({"engine", e});
  s.aerodynamics.reference_area_m2 = 0.8;
  s.aerodynamics.cd_power_off = LinearTable({0.0, 0.8, 1.2, 3.0}, {0.30, 0.35, 0.55, 0.40});
  s.aerodynamics.cd_power_on = LinearTable({0.0, 0.8, 1.2, 3.0}, {0.25, 0.30, 0.50, 0.35});
  s.aerodynamics.cl = LinearTable({0.0}, {0.05});
  s.aerodynamics.cy = LinearTable({0.0}, {-0.02});
  m.vehicle.stages.push_back(s);
  m.vehicle.payload_mass_kg = 100.0;
  SteeringPhase phase;
  phase.epsilon_rad = LinearTable({0.0, 100.0}, {1.0 * kDegToRad, -0.5 * kDegToRad});
  phase.mu_rad = LinearTable({0.0}, {0.4 * kDegToRad});
  m.steering.phases = {phase};
  m.end.max_time_s = 300.0;
  m.output.interval_s = 10.0;
  // NOTE: 1e-14, not the 1e-12 the criterion was first stated at. The C_D(Mach) nodes are C0
  // kinks crossed inside steps, where the error estimate fails: at 1e-12 the two flights then
  // differ by 1e-7 to 1e-5 m/s depending on where the steps happen to fall (60% of starts
  // perturbed by 1e-11 rad exceeded 1e-6 m/s), which says nothing about the formulations. At
  // 1e-14 they agree to 1e-8 m/s, a hundredth of the criterion.
  m.integrator.relative_tolerance = 1e-14;
  m.integrator.absolute_tolerance = 1e-14;
  return m;
}

FormulationComparison compare_formulations() {
  FormulationComparison c;
  c.cartesian = simulate(powered_then_coasting_mission(Formulation::cartesian));
  c.flight_path = simulate(powered_then_coasting_mission(Formulation::flight_path));
  const auto& a = c.cartesian.trajectory;
  const auto& b = c.flight_path.trajectory;
  c.same_samples = !a.empty() && a.size() == b.size();
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
    if (a[i].time_s != b[i].time_s) c.same_samples = false;
    c.max_position_difference_m =
        std::max(c.max_position_difference_m, (a[i].r_pcpf_m - b[i].r_pcpf_m).norm());
    c.max_velocity_difference_m_s =
        std::max(c.max_velocity_difference_m_s, (a[i].v_rel_pcpf_m_s - b[i].v_rel_pcpf_m_s).norm());
  }
  // NOTE: a maximum of q is an extremum: its time is ill-conditioned (a state difference δ moves
  // it by ≈ sqrt(δ / q̈)), its value is not; so for max q the value is compared, for the other
  // events the time.
  const auto& ea = c.cartesian.events;
  const auto& eb = c.flight_path.events;
  c.same_events = ea.size() == eb.size();
  for (std::size_t i = 0; i < std::min(ea.size(), eb.size()); ++i) {
    if (ea[i].kind != eb[i].kind) {
      c.same_events = false;
      continue;
    }
    if (ea[i].kind == EventKind::max_dynamic_pressure) {
      const double q = ea[i].state.dynamic_pressure_Pa;
      c.max_dynamic_pressure_difference_rel =
          std::max(c.max_dynamic_pressure_difference_rel,
                   std::abs(q - eb[i].state.dynamic_pressure_Pa) / std::abs(q));
    } else {
      c.max_event_time_difference_s = std::max(c.max_event_time_difference_s,
                                               std::abs(ea[i].state.time_s - eb[i].state.time_s));
    }
  }
  return c;
}

}  // namespace ascent::verification
