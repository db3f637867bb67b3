// Thrust steering programs.
//
//  - velocity_relative: seed 1 §3.1.2: the thrust axis is deflected from the Earth-relative
//  velocity
//    by ε (in its vertical plane, positive up) and μ (out of it, positive to the right), seed
//    eq. 13. ε = μ = 0 is a gravity turn.
//  - attitude: thrust elevation θ above the local (geodetic) horizon and azimuth ψ from north
//  towards
//    east: a vertical rise (θ = 90°), a pitch-over kick, or any pitch program.
// A program is a list of phases, entered in order; phase k starts at its start time (since launch,
// s), at an event or a condition (vehicle/trigger.hpp) and runs until phase k+1 starts. Angle tables are in radians vs time since launch; one node means a constant.
// While on the launch rail the thrust is along the rail, whatever the program says.
#pragma once

#include <vector>

#include "ascent/math/interpolation.hpp"
#include "ascent/vehicle/trigger.hpp"

namespace ascent {

enum class SteeringMode { velocity_relative, attitude };

struct SteeringPhase {
  SteeringMode mode = SteeringMode::velocity_relative;
  /// What starts the phase once the one before has started (the first phase starts at launch).
  /// NOTE: a phase's trigger is live only while the phase before it flies, except a time, which
  /// starts its phase at that time whatever flies then.
  Trigger start = Trigger::at_time(0.0);
  LinearTable epsilon_rad = LinearTable({0.0}, {0.0});  ///< velocity_relative
  LinearTable mu_rad = LinearTable({0.0}, {0.0});       ///< velocity_relative
  LinearTable elevation_rad = LinearTable({0.0}, {0.5 * 3.14159265358979323846});  ///< attitude
  LinearTable azimuth_rad = LinearTable({0.0}, {0.0});                             ///< attitude
};

struct SteeringSettings {
  std::vector<SteeringPhase> phases{SteeringPhase{}};
};

}  // namespace ascent
