// Failures and emergencies: what stops working during an approach, from when, and how
// the environment can turn (docs/physics.md §6; the seven of van Doorn & Buchner, MARIN).
//
// A failure is injected at a position (distance of the bow to the connection point: on an
// approach when d <= at_distance, on a departure when the bow has backed away to
// d >= at_distance) or at a time (t >= at_time) and acts from then on:
//   engine          the engine trips: the shaft runs down to 0 at the engine's rate limit
//                   (advance_engine with n = 0) and never restarts
//   rudder          the steering gear fails: the rudder stays at its angle of that moment
//   rudder_hard_over the steering gear runs away: the rudder goes hard over (to the side it
//                   is on, starboard when amidships) at its rate and stays there
//   human           the mooring master errs (assumption, a model of a slip, not of
//                   fatigue): his orders stop for human.delay (late), and the first
//                   telegraph order he then gives is the opposite one (full ahead for full
//                   astern, and so on), which he corrects only after another human.delay
//   tug             the named tug's line parts: its force goes to zero for good
//   squall          the wind ramps linearly from its mean to squall.peak_speed, turning to
//                   come from squall.from, over squall.rise_time; holds for
//                   squall.hold_time; then falls back over squall.rise_time
//   tide_rip        the current vector changes linearly over tide_rip.time by
//                   tide_rip.speed_change in speed and tide_rip.turn in direction, and
//                   stays; its time derivative enters the ship's equations (vessel.hpp)
//   blackout        engine and rudder both lost (the engine trips, the rudder stays put)
// The mooring master notices after detection_delay and aborts (emergency procedure):
// telegraph full astern when the engine is available, every tug pulls its hardest away
// from the facility (a stern tug straight astern), rudder hard over towards the side of
// the track with more room, no more connection. The run then ends `aborted_clear` once
// the tanker has been out of the domain and not closing on the facility for
// clear_time, or earlier as a near miss or collision.
#pragma once
#include <optional>
#include <string_view>

#include "engine/vessel.hpp"

namespace offrisk::engine {

enum class FailureType { kNone, kEngine, kRudder, kRudderHardOver, kHuman, kTug, kSquall, kTideRip, kBlackout };

/// The name used in files and on the command line ("engine", "rudder", "rudder_hard_over",
/// "human", "tug", "squall", "tide_rip", "blackout"; "none").
const char* failure_name(FailureType t) noexcept;
/// The type of a name, or nullopt for an unknown one.
std::optional<FailureType> failure_from_name(std::string_view name) noexcept;
/// The known names, comma separated, for messages.
const char* failure_names() noexcept;

/// Parameters of the failures and of the emergency procedure. Defaults: assumptions,
/// stated in scenarios/README.md ([failure]).
struct FailureParams {
  double detection_delay = 30.0;    ///< from the failure to the abort [s], >= 0
  double clear_time = 300.0;        ///< not closing and out of the domain this long ends the run clear [s]
  double human_delay = 60.0;        ///< the late order, and the time to correct the wrong one [s]
  int tug = 0;                      ///< index of the tug whose line parts
  double squall_peak_speed = 45.0 * 1852.0 / 3600.0;  ///< [m/s]
  double squall_from = 3.14159265358979323846;  ///< direction the squall comes FROM, relative to the track [rad]: from astern, onto the facility
  double squall_rise_time = 120.0;  ///< [s], > 0
  double squall_hold_time = 600.0;  ///< [s], >= 0
  double tide_rip_speed_change = 1.0 * 1852.0 / 3600.0;  ///< added to the current speed [m/s]
  double tide_rip_turn = 0.0;       ///< turn of the current direction, clockwise [rad]
  double tide_rip_time = 300.0;     ///< [s], > 0
};

/// One failure of one run.
struct FailureSpec {
  FailureType type = FailureType::kNone;
  std::optional<double> at_distance;  ///< fails when d <= this on an approach, d >= this on a departure [m]
  std::optional<double> at_time;      ///< or when t >= this [s]
  FailureParams p;
};

/// The environment at time t [s] of a run whose failure f happened at t_fail [s] (nullopt:
/// not yet): base unchanged, except during and after a squall (wind speed and direction,
/// coming from track_heading + squall_from) or a tide rip (current vector and its rate).
/// Pure, noexcept.
Environment environment_at(const Environment& base, const FailureSpec& f,
                           std::optional<double> t_fail, double track_heading, double t) noexcept;

}  // namespace offrisk::engine
