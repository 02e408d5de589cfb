// One fast-time approach (or departure) of the offtake tanker to a facility: the scenario
// drives the LQ mooring master (autopilot.hpp), whose orders move the engine, the rudder
// and the tugs; the run ends connected (after the hold), clear, against the facility's
// domain or outline, diverged or timed out (docs/physics.md §4, §5, §7).
//
// Geometry. The track is a straight line in the facility frame f through the connection
// point, sailed in direction track_angle_f (0 = parallel to the facility's heading, i.e.
// a tandem approach from astern). The distance to go d is measured along the track from
// the tanker's bow to the connection point. The required speed u_ref(d) is a table.
// Events: the tugs are made fast when d <= tug_fast_distance; the hawser is connected when
// the bow is within connect_tolerance of the connection point and the speed over ground
// below connect_speed, with the hawser at most slightly stretched (its tension made fast
// there no more than connect_max_tension, what the pick-up winch can heave in); then the tanker is held for
// hold_duration (speed zero, never closer than the connection point) while the hawser
// tension is recorded; a hawser break ends the hold (no position is asked for along the track then: the tanker lies where the
// stern tug's hold-back balances the hawser). A departure starts connected at the connection point, lets go the hawser and
// backs away along the track until d >= depart_distance.
// Operational abort: an approach that cannot be completed is called off, as offloading
// procedures require (abort criteria on the position relative to the planned track and on
// time): when the bow is more than abort_cross_track + d tan(abort_corridor) off the track
// (a funnel narrowing to the connection point), or the bow has overshot the connection
// point by more than connect_tolerance unconnected (with abort_cross_track set), or it has
// come within connect_tolerance of the point's abeam more than abort_missed_by off the
// track (the point missed: at a creep no stern actuator moves a VLCC's bow tens of metres
// sideways, and a master backs off and tries again), or abort_after has
// passed without a connection, the mooring master follows the emergency procedure of
// failure.hpp (no failure needed) and the run ends `aborted_clear` once clear — or a near
// miss or collision on the way out. Without it such a run would only time out and its
// probability stay unassessed.
// Detection is continuous in time (contact.hpp): the first entry of the domain is a near
// miss, the first contact with the outline a collision (the run ends there).
//
// The run, phase by phase:
//   approach    from start_distance along the track at u_ref(d), the tugs made fast at
//               tug_fast_distance; a failure may strike at its distance or time.
//   connection  bow within connect_tolerance, slower than connect_speed, hawser slack or
//               taking no more than connect_max_tension:
//               the hawser is made fast and the hold begins.
//   hold        hold_duration on the hawser, never closer than the connection point; the
//               run ends `connected` (also when the hawser breaks).
//   departure   from the connection point, hawser let go, astern at depart_speed; the run
//               ends `aborted_clear` at depart_distance.
//   emergency   a failure detected (after detection_delay; a human slip is corrected
//               instead), or the approach called off: the emergency procedure until clear
//               for clear_time (`aborted_clear`).
//   In every phase a contact with the outline ends the run (`collision`), as do a
//   non-finite state (`diverged`) and max_duration (`timeout`).
// Where each decision lives:
//   - engine/approach_phases.cpp, the procedure: the failure and the aborts, every phase
//     transition above, and the mooring master's orders in each phase — the reference he
//     steers to (u_ref, along-track error, crab allowance), decide() or the emergency
//     procedure, the human slip. Its header lists the order of one time step.
//   - engine/autopilot.cpp: how he turns errors into orders within a phase (LQ gain,
//     allocation, hysteresis and dwell).
//   - engine/approach.cpp: the loop and the physics of the step — the start of the run,
//     tug and hawser forces, the trace sample, the ship's step, the facility's swing,
//     contact detection and the outcome.
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "engine/autopilot.hpp"
#include "engine/conduct.hpp"
#include "engine/contact.hpp"
#include "engine/facility.hpp"
#include "engine/failure.hpp"
#include "engine/gust.hpp"
#include "engine/slow_drift.hpp"
#include "engine/hawser.hpp"
#include "engine/table.hpp"
#include "engine/tug.hpp"
#include "engine/vessel.hpp"

namespace offrisk::engine {

enum class RunStatus : std::uint8_t { kConnected, kAbortedClear, kNearMiss, kCollision, kDiverged, kTimeout };
/// The status names of docs/physics.md §7 ("connected", "aborted_clear", ...).
const char* status_name(RunStatus s) noexcept;

enum class ScenarioKind { kApproach, kDeparture };

/// How the run is integrated in time (docs/physics.md §1).
///   kRk4       the reference: every step dt, the ship by one RK4 step, the mooring master
///              looking every step (deciding every control_interval).
///   kAdaptive  steps of k dt (k >= 1) where nothing happens, the ship over each by the
///              Bogacki–Shampine 3(2) pair under AdaptiveTolerance (vessel.hpp), the master
///              deciding once a step at most; the step is dt again near every event that
///              a step's start decides: the failure's position or time and anything after
///              it, the tugs made fast, the connection zone, the call-off funnel and
///              time, the timeout, a trace sample, and the facility's domain (a step moves
///              no point of the tanker more than a quarter of the distance bound to it).
///              A step is at most the autopilot's control_interval: the master decides as
///              often as under the reference (a decision interval grown with the distance
///              to go changed the outcomes, docs/store.md §3). The hold on the hawser
///              takes such steps too, up to its end (the hawser's load is evaluated at
///              every stage, vessel.hpp StateLoad, under both integrators); departures
///              and emergencies run at dt throughout. Between two
///              steps under the same actuation, environment and extra load the pair's
///              last stage is the next one's first (vessel.hpp AdaptiveCarry).
enum class Integrator { kRk4, kAdaptive };
/// "rk4" or "adaptive".
const char* integrator_name(Integrator i) noexcept;

/// The planned manoeuvre, relative to the facility.
struct ApproachScenario {
  ScenarioKind kind = ScenarioKind::kApproach;
  double track_angle_f = 0.0;      ///< direction sailed, in f [rad]
  double start_distance = 0.0;     ///< d at t = 0 [m], > 0 (approach)
  Table1d speed_by_distance;       ///< u_ref [m/s] vs d [m] (approach); d increasing
  double start_speed = 0.0;        ///< speed over ground at t = 0 [m/s]
  bool engine_available = true;    ///< false: the engine stays stopped for the whole run
  double tug_fast_distance = 0.0;  ///< tugs made fast when d <= this [m]
  double connect_tolerance = 0.0;  ///< bow within this of the connection point [m]
  double connect_speed = 0.0;      ///< and speed over ground below this [m/s]
  double connect_max_tension = 0.0;  ///< and the hawser, made fast there, would pull no more than this [N]
  double hold_duration = 0.0;      ///< [s]
  double depart_distance = 0.0;    ///< departure ends clear at this d [m]
  double depart_speed = 0.0;       ///< astern speed asked for when departing [m/s], > 0
  double area_radius = 0.0;        ///< the manoeuvring area: a circle about the connection point [m]
  double abort_cross_track = 0.0;  ///< the mooring master calls the approach off when the bow is further off the track [m]; 0: never
  double abort_corridor = 0.0;     ///< ... widened by d tan(this) at distance to go d: a funnel [rad]
  double abort_missed_by = 0.0;    ///< ... or when within connect_tolerance of the point's abeam further off the track than this [m]; 0: never
  double abort_after = 0.0;        ///< ... or when not connected this long after the start [s]; 0: never
  double dt = 0.5;                 ///< time step [s] (the reference's; the adaptive integrator's smallest)
  Integrator integrator = Integrator::kRk4;  ///< the reference unless a file says otherwise
  double max_duration = 0.0;       ///< timeout [s]
  double trace_interval = 10.0;    ///< decimation of the trace [s]
};

/// Everything that does not change during a run: shared read-only by threads.
struct ApproachModel {
  Vessel vessel;
  Facility facility;
  std::vector<Tug> tugs;            ///< at most kMaxTugs
  std::optional<Hawser> hawser;     ///< none: connection is only a position
  Eigen::Vector2d bow_chock_b{0.0, 0.0};  ///< hawser point on the tanker [m], b
  Polygon outline_b;                ///< the tanker's outline in b
  ApproachScenario scenario;
  AutopilotParams autopilot;
  AutopilotDesign design;           ///< from design_autopilot()
};

/// One sample of the decimated trace.
struct TraceSample {
  double t, x, y, psi, u, v, r;          ///< [s, m, m, rad, m/s, m/s, rad/s]; x, y of midship in n
  double rps, rudder;                    ///< actual shaft speed [rev/s] and rudder angle [rad]
  int telegraph;                         ///< telegraph order carried out (0 full astern .. 8 full ahead)
  int telegraph_intended;                ///< the order the mooring master meant (differs in a human slip)
  double rudder_order;                   ///< [rad]
  std::array<double, kMaxTugs> tug_force, tug_direction;  ///< delivered [N], direction on the ship in b [rad]
  double hawser_tension;                 ///< [N]
  double distance_to_go;                 ///< d [m]
  double cross_track;                    ///< offset of the bow to starboard of the track [m]
  double facility_distance;              ///< tanker outline to facility outline [m]
  double wind_speed, wind_from;          ///< wind at this instant [m/s], coming FROM [rad]
  double current_speed, current_towards; ///< current at this instant [m/s], GOING TO [rad]
  bool failed;                           ///< the failure has happened
  bool aborted;                          ///< the emergency procedure is on
};

/// A first entry of the domain or first contact with the outline.
struct Impact {
  double time = 0.0;                 ///< [s]
  Eigen::Vector2d point_n{0, 0};     ///< contact point [m]
  double speed = 0.0;                ///< speed of the tanker's material point there [m/s]
  double normal_speed = 0.0;         ///< its component into the obstacle [m/s]
  double energy = 0.0;               ///< ½ (m + a) v_n² [J]
};

/// The moment of the connection, for a phase that continues from it (the tandem
/// offloading of offload/tandem.hpp, `offrisk sim --offload`).
struct Connection {
  double time = 0.0;               ///< [s]
  State tanker = State::Zero();    ///< the tanker's state, as VesselState::x
  double facility_heading = 0.0;   ///< ψ_F then [rad] (a turret FPSO has swung)
  Environment env;                 ///< the environment then (a failure's change included)
};

/// The result of one run (docs/physics.md §7).
struct Outcome {
  RunStatus status = RunStatus::kTimeout;
  const char* reason = "";           ///< why the run ended, one static sentence
  double end_time = 0.0;             ///< [s]
  std::optional<Impact> near_miss;   ///< first entry of the domain
  std::optional<Impact> collision;   ///< first contact with the facility
  double min_distance = 0.0;         ///< least outline-to-outline distance [m]
  double max_engine_fraction = 0.0;  ///< max |ordered rpm| / full ahead rpm [-]
  double max_rudder = 0.0;           ///< max |rudder angle| [rad]
  std::array<double, kMaxTugs> tug_mean_fraction{}, tug_max_fraction{};  ///< of bollard pull [-]
  bool stayed_in_area = true;
  double peak_hawser_tension = 0.0;  ///< [N]
  bool hawser_broken = false;
  std::optional<double> time_to_connect;  ///< [s]
  std::optional<Connection> connection;   ///< the state at the connection (not stored)
  FailureType failure = FailureType::kNone;  ///< the failure of the case
  std::optional<double> failure_time;     ///< when it happened [s]
  std::optional<double> abort_time;       ///< when the mooring master aborted [s]
  Conduct conduct;                        ///< how the orders were given until connected (conduct.hpp)
  long steps = 0;                         ///< time steps taken (the loop's; not stored)
  long evaluations = 0;                   ///< evaluations of the ship's derivative (not stored)
};

/// The wave groups of one run: the mean wave drift modulated by the groups of a seeded
/// JONSWAP sea (slow_drift.hpp, Newman 1974), evaluated every step at the tanker's midship
/// for the Tp and direction of the moment. Off by default.
struct WaveGroupSpec {
  bool on = false;
  std::uint64_t seed = 1;  ///< the sea's realisation
};

/// Components of the approach's wave-group sea (assumption: 64, half the offloading
/// phase's 128: over 10 h the factor's mean is 0.999-1.001 and its standard deviation
/// 0.96-1.00 for three seeds, as 128's 0.998-1.002 and 0.96-0.98 (tests/engine_wave_groups_test.cpp,
/// tests/offload_slow_drift_test.cpp), and a step pays 64 complex exponentials, not 128).
constexpr int kApproachWaveGroupComponents = 64;

/// The environment of one run and its failure (failure.hpp: squalls and tide rips change
/// the environment from the failure moment on), its gusts (gust.hpp: realised once at the
/// start about env.wind_speed as the 1-hour mean, added to the wind of every step) and its
/// wave groups (WaveGroupSpec). kNone and off, the defaults, leave the run as it was
/// without them, bit for bit.
struct ApproachCase {
  Environment env;
  FailureSpec failure;
  GustSpec gust;
  WaveGroupSpec wave_groups;
};

/// Simulates one run. Pure: the same model and case give bit-identical outcomes. The
/// trace, when given, is cleared and filled with samples every trace_interval.
Outcome simulate_approach(const ApproachModel& m, const ApproachCase& c,
                          std::vector<TraceSample>* trace = nullptr);

}  // namespace offrisk::engine
