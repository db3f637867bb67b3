// The contract of an event (after Orekit's EventDetector): a switching function g(t, x) of the
// flight, the direction in which its zero crossing is an event, a convergence threshold in
// seconds, a largest check interval in seconds and a handler. Each built-in event is one detector,
// made by make_event_detectors from the mission's settings; adding an event adds a detector, and
// the integration loop does not change.
//
// The loop samples g at least every max_check_s seconds of flight inside each step (and at every
// step's end), and where g changed sign in the detector's direction locates the crossing on the
// integrator's dense output to within threshold_s (Illinois regula falsi, Dowell & Jarratt 1971)
// and calls the handler at the first instant past it. A crossing there and back within less than
// max_check_s may be missed: that is the check interval's meaning.
#pragma once

#include <memory>
#include <vector>

#include "ascent/mission/mission.hpp"
#include "ascent/simulation/flight_point.hpp"

namespace ascent {

class FlightSequencer;

/// What a handler asks of the integration (Orekit's Action).
enum class EventAction {
  proceed,  ///< nothing changed: go on with the step
  restart,  ///< the mode, the state or the schedule changed: restart the integration there
};

class EventDetector {
 public:
  /// direction: +1, g rises through zero; −1, g falls through zero; 0, either.
  EventDetector(int direction, double threshold_s, double max_check_s)
      : direction_(direction), threshold_s_(threshold_s), max_check_s_(max_check_s) {}
  virtual ~EventDetector() = default;
  EventDetector(const EventDetector&) = delete;
  EventDetector& operator=(const EventDetector&) = delete;

  int direction() const { return direction_; }
  double threshold_s() const { return threshold_s_; }
  double max_check_s() const { return max_check_s_; }

  /// Whether the detector looks for its event in the flight's present state of the sequence.
  /// Asked at every restart of the integration and after every event handled (an event that
  /// changes what is armed always restarts the integration, or disarms only its own detector).
  virtual bool armed(const FlightSequencer& sequence) const = 0;
  /// The switching function at the instant (SI units of its quantity).
  virtual double g(FlightInstant& at) const = 0;
  /// Whether a crossing seen at the sample `at_b`, where g = g_b, after a sample interval of
  /// interval_s seconds, is worth locating. A crossing not worth it is consumed.
  virtual bool worth_locating(FlightInstant& at_b, double g_b, double interval_s) const {
    (void)at_b, (void)g_b, (void)interval_s;
    return true;
  }
  /// The handler, at the first instant t past the crossing, state x (Cartesian).
  virtual EventAction on_event(double t, const State& x, FlightSequencer& sequence) = 0;

 private:
  int direction_;
  double threshold_s_;
  double max_check_s_;
};

/// The detectors of the built-in events that `mission` needs, and one for each condition trigger
/// of its sequence (sequence.condition_triggers()).
std::vector<std::unique_ptr<EventDetector>> make_event_detectors(const MissionSettings& mission,
                                                                 const FlightSequencer& sequence);

}  // namespace ascent
