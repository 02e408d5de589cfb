// The inside of simulate_approach() (approach.hpp): the state of one run and the
// functions that make up one time step. Internal to engine/ (included by approach.cpp,
// approach_phases.cpp and manual_run.cpp, the bridge's run steered from outside, only);
// not part of the engine's interface.
//
// The procedure lives in approach_phases.cpp — where to look when the procedure changes:
//   the failure and the aborts    failure_and_aborts(): the failure at its position or
//                                 time, the abort after its detection, the approach called
//                                 off (off the funnel or too late)
//   the phase transitions         end_or_advance_phase(): connect (approach -> hold), hold
//                                 ended, departed clear, timeout, emergency clear; the tugs
//                                 made fast
//   the mooring master's orders   reference_for(): what he steers to in each phase (u_ref,
//                                 along-track error, crab allowance); give_orders(): decide()
//                                 (autopilot.hpp) or the emergency procedure (failure.hpp),
//                                 and the human slip
// The physics of the step lives in approach.cpp: the start of the run, the tug and hawser
// forces, the trace sample, the ship's step and the contact detection, the outcome.
//
// One time step, in this order (the order is part of the result: runs are bit-identical
// for the same model and case):
//   look_at -> failure_and_aborts -> environment_at (failure.hpp) -> end_or_advance_phase
//   -> reference_for -> give_orders -> conduct -> tugs and hawser -> trace -> step
//   -> facility swing -> contact detection.
// Nothing here allocates: the run's buffers are sized when the run starts.
#pragma once
#include <array>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "engine/approach.hpp"

namespace offrisk::engine::detail {

enum class Phase { kApproach, kHold, kDeparture, kEmergency };

/// The track in n: through the connection point, unit direction t, starboard normal k.
struct Track {
  Eigen::Vector2d point, t, k;  ///< [m], [-], [-]; n
  double heading;               ///< direction sailed [rad]
};

/// The track for the facility's present heading.
Track track_in_n(const ApproachModel& m, const FacilityState& fs) noexcept;

/// Everything that changes during one run, and the figures fixed at its start.
struct Run {
  Phase phase = Phase::kApproach;
  VesselState s;                      ///< the tanker, and the run's time s.time
  FacilityState fs;                   ///< the facility (a turret FPSO swings)
  PlacedFacility placed;              ///< its outline, domain and points in n for fs
  Track tr;                           ///< the track in n for fs
  AutopilotState ap;                  ///< what the mooring master has ordered
  ConductTally conduct;               ///< how he gave the orders, until connected
  std::array<TugState, kMaxTugs> tugs{};
  int n_tugs = 0;                     ///< tugs in use, <= kMaxTugs
  std::array<double, kMaxTugs> tug_fraction_sum{};  ///< sum over steps of force / bollard pull [-]
  long tug_samples = 0;               ///< steps in that sum
  HawserState hawser{false, false, 0.0};
  double hold_start = 0.0;            ///< time of the connection [s]
  double last_distance = 0.0;         ///< the last exact outline-to-outline distance [m]
  double moved = 0.0;                 ///< bound on any point's displacement since then [m]
  double next_trace = 0.0;            ///< time of the next trace sample [s]
  std::optional<double> t_fail;       ///< when the failure happened [s]
  bool tugs_made_fast = false;
  double stuck_rudder = 0.0;          ///< the rudder angle a failed steering gear holds [rad]
  double clear_since = -1.0;          ///< emergency: clear (see emergency_clear) since [s]; < 0: not clear
  const char* called_off = nullptr;   ///< the operational abort, without a failure: why (the outcome's reason), or none
  ContactWorkspace ws_outline, ws_domain;
  GustSeries gusts;                   ///< the run's gust realisation (empty: none), made by start_run
  SlowDrift wave_groups;              ///< the run's wave-group sea (n = 0: none), made by start_run
  AdaptiveCarry carry;                ///< the adaptive integrator's last stage, for the next step's first (vessel.hpp)

  // fixed at the start
  double target_heading = 0.0;        ///< the heading a weathervaning facility swings to [rad]
  double body_radius = 0.0;           ///< of the tanker's outline about midship [m]
  double full_ahead = 0.0;            ///< shaft speed at full ahead [rev/s]
  double domain_reach = 0.0;          ///< the domain lies within this of the outline [m]
  bool engine_fails = false;          ///< the case's failure takes the engine
  bool rudder_fails = false;          ///< ... or the steering gear
};

/// What the mooring master sees at the start of a step, from the bow.
struct Look {
  Eigen::Vector2d bow;      ///< the bow chock [m], n
  double d;                 ///< distance to go along the track [m]
  double across;            ///< offset to starboard of the track [m]
  double speed_over_ground; ///< [m/s]
  double u_track;           ///< speed over ground along the track [m/s]
  double psi;               ///< the heading looked at [rad], x[kPsi]
  double cos_psi, sin_psi;  ///< its cos and sin, for tugs_and_hawser at the same heading
};

Look look_at(const ApproachModel& m, const Run& run) noexcept;

/// The failure and abort events of this step (may switch to Phase::kEmergency).
void failure_and_aborts(const ApproachModel& m, const FailureSpec& fail, const Look& k, Run& run,
                        Outcome& out) noexcept;

/// The phase transitions of this step. Returns true when the run ends here (connected and
/// held, departed clear, timed out, clear after an emergency), with out.status and
/// out.reason set.
bool end_or_advance_phase(const ApproachModel& m, const FailureSpec& fail, const Look& k, Run& run,
                          Outcome& out) noexcept;

/// What the mooring master steers to in the present phase.
struct Reference {
  double u_ref;  ///< speed asked for along the track [m/s]
  double along;  ///< along-track position error [m]
  double crab;   ///< heading allowance into the cross-track current [rad]
};

Reference reference_for(const ApproachModel& m, Phase phase, const Look& k, const Environment& env,
                        const Track& tr) noexcept;

/// The mooring master's orders for this step, into run.ap. Returns the telegraph step
/// carried out (differs from run.ap.telegraph in a human slip).
int give_orders(const ApproachModel& m, const FailureSpec& fail, const Look& k, const Environment& env,
                const Reference& ref, Run& run) noexcept;

// ---------------------------------------------------------------------------------------
// the step's glue (approach.cpp), shared by simulate_approach() and the run steered from
// outside (manual_run.cpp), so that the two step the same models the same way

/// the start of the run: the facility, its outline and domain in n; the tanker on the
/// track at the scenario's distance and speed. Allocates the run's buffers (set-up only).
void start_run(const ApproachModel& m, const ApproachCase& c, Run& run, Outcome& out);

/// tugs and hawser act on the ship through tau_ext
struct ExternalForces {
  Eigen::Vector3d tau_b;        ///< over the step: the tugs at its end [N, N, N m], b
  Eigen::Vector3d tau_start_b;  ///< the same with the tugs at the step's start (the adaptive step goes linearly between)
  double hawser_tension;        ///< at the step's start [N]
  bool hawser_acts;             ///< the hawser is fast and whole: its load is the ship's state load over the step
};

/// advances the tugs over h [s] (a step of `multiple` reference steps) and updates the
/// hawser; their load on the ship and the run's tug and hawser figures. k is this step's
/// look: its cos and sin of the heading are taken when the heading is still the same bits
ExternalForces tugs_and_hawser(const ApproachModel& m, const Look& k, const Environment& env, double h, int multiple,
                               Run& run, Outcome& out);

/// one trace sample every trace_interval (the trace grows)
void sample_trace(const ApproachModel& m, const Look& k, const Environment& env, double tension, int telegraph,
                  Run& run, const Outcome& out, std::vector<TraceSample>& trace);

/// one step of h [s] of the ship by `integrator` under the orders carried out; false when
/// the state became non-finite
bool step_ship(const ApproachModel& m, const Environment& env, const ExternalForces& ext, int telegraph, double h,
               Integrator integrator, double& substep, Run& run, Outcome& out);

/// the facility swings (turret) and is re-placed, with the track
void swing_facility(const ApproachModel& m, double h, Run& run);

/// continuous detection against domain and outline over the step of h [s] from x_prev;
/// true on a collision, which ends the run
bool detect_contact(const ApproachModel& m, const Pose& from, const State& x_prev, double h, Run& run, Outcome& out);

/// the outcome once the run has ended
void finish_run(const Run& run, Outcome& out);

}  // namespace offrisk::engine::detail
