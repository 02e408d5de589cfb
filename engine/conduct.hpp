// How the mooring master handled the ship: the figures a mooring master, tug master or
// offloading engineer reads off a trace to judge whether the orders were those of a
// competent crew (issue "a steady mooring master"; docs/physics.md §4 "Orders as a human
// gives them", "Conduct").
//
// Counted from the orders at every time step (not from the decimated trace, which could
// miss an order given and taken back between two samples), over the manoeuvre proper: an
// approach until the hawser is connected, a departure until it ends, and in either case
// never after an abort (the emergency procedure is not the conduct being judged).
//
//   telegraph_changes   orders given to the engine room (any change of telegraph step)
//   engine_reversals    changes of the shaft's direction ordered: an ahead order after an
//                       astern one or the reverse, stop between them not counting as a
//                       direction (a slow-speed diesel reverses through a stop and an air
//                       start, so these are what the engine room feels)
//   tug_on_off_cycles   a tug's ordered force dropping to zero and coming back, per tug,
//                       summed over the tugs (a stern tug let go slack and asked again)
//   tug_order_changes   orders to the tugs (a change of force or direction), summed
//   flip_backs          an order A -> B -> A on one actuator (telegraph, or one tug's
//                       order) with the return within kFlipBackWindow of the first change:
//                       a limit cycle a competent master does not give
//   rudder_limit_time   time with the ordered rudder within 0.5 deg of its maximum [s]
//   cross_track, speed  RMS and maximum of the bow's cross-track offset [m] and of the
//                       speed error u_track - u_ref [m/s] (time-weighted by the step)
// Per hour: each count divided by the duration observed (per_hour()).
#pragma once
#include <array>
#include <cmath>

#include "engine/autopilot.hpp"

namespace offrisk::engine {

/// An order returning to its previous value within this time counts as a flip-back [s]
/// (3 minutes: the window of the behaviour criterion, assumption of the issue that set it).
constexpr double kFlipBackWindow = 180.0;

/// The figures of one run's conduct (file comment). Counts are exact; times in s.
struct Conduct {
  double duration = 0.0;            ///< time observed [s]
  int telegraph_changes = 0;
  int engine_reversals = 0;
  int tug_on_off_cycles = 0;
  int tug_order_changes = 0;
  int flip_backs = 0;
  double rudder_limit_time = 0.0;   ///< [s]
  double cross_track_rms = 0.0, cross_track_max = 0.0;  ///< [m]
  double speed_error_rms = 0.0, speed_error_max = 0.0;  ///< [m/s]

  /// count per hour of observed time (0 when nothing was observed) [1/h]
  double per_hour(int count) const noexcept {
    return duration > 0.0 ? static_cast<double>(count) * 3600.0 / duration : 0.0;
  }
  /// fraction of the observed time with the rudder at its limit [-]
  double rudder_limit_fraction() const noexcept { return duration > 0.0 ? rudder_limit_time / duration : 0.0; }
};

/// The running tally: observe() once per time step with the orders in force over it, then
/// finish(). No allocation.
class ConductTally {
 public:
  /// One step of dt [s] with the orders in force, the rudder limit [rad], the bow's
  /// cross-track offset [m] and the speed error [m/s].
  void observe(double time, double dt, const AutopilotState& orders, int n_tugs, double rudder_limit,
               double cross_track, double speed_error) noexcept;
  /// The figures (RMS from the sums so far).
  Conduct finish() const noexcept;

 private:
  struct Stream {  // one actuator's order history for the flip-back test
    bool started = false;
    double value = 0.0, previous = 0.0, direction = 0.0, previous_direction = 0.0;
    double changed_at = -1e300;
    bool has_previous = false;
  };
  bool change(Stream& s, double value, double direction, double time) noexcept;

  Conduct c_;
  double sum_ct2_ = 0.0, sum_se2_ = 0.0;
  Stream telegraph_;
  std::array<Stream, kMaxTugs> tug_{};
  std::array<bool, kMaxTugs> tug_on_{}, tug_was_on_{};
  int last_direction_ = 0;  // sign of the last non-stop telegraph order
};

}  // namespace offrisk::engine
