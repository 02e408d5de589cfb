// The mooring master: an LQ autopilot that turns track and speed errors into discrete,
// human-like orders for the engine, the rudder and the tugs (docs/physics.md §4; van Doorn &
// Buchner, MARIN, Fig. 10).
//
// 1. Errors in the track frame (along, across, heading, surge speed, sway, yaw rate):
//      e = [s - s_ref, c, psi - psi_track, u - u_ref, v, r].
// 2. Demanded generalised force from the LQ gain of the linear low-speed model (lq.hpp):
//      tau_LQ = -K e,   K from the algebraic Riccati equation with Bryson weights.
// 3. The mooring master's internal model uses the ship's velocities (not in the gain):
//      tau = tau_LQ - F_env(x) - D nu_r,
//    where F_env are the hull, wind and wave loads the ship feels now with its actuators
//    idle and D the damping of the linear model, so the ship under tau behaves as the
//    linear model the gain was designed for (feedback linearisation).
// 4. Allocation as a tandem crew shares the work (van Doorn & Buchner Fig. 12: the stern
//    tug holds a steady pull astern and to one side for the whole approach):
//    - surge: the stern tug on its towline is the speed control, its pull astern
//      P = X_e(step) - X, the engine's surge force at its present telegraph step less the
//      (low-pass filtered, surge_filter_time) surge demand; the engine is the trim, moved
//      one step only when P has stayed outside [holdback, stern_tug_max_fraction x BP] for
//      engine_dwell (a reversal of the shaft for reversal_dwell). Without a stern tug the
//      engine alone follows the demand, one step at a time with a dead band (item 5).
//    - yaw: the heading loop's moment N. The tugs take its slow part (low-pass,
//      tug_yaw_filter_time) as a lateral pull at the stern on the quarter they are on; a
//      tug is sent round to the other quarter only when the slow demand there exceeds
//      tug_side_change_fraction x BP (for side_change_dwell); otherwise it is kept on its
//      side: ordered at most dead astern of the ship (not of the track: crabbed, that lies
//      on her other side) and never nearer the other side than kTugSideMargin inside the
//      band about dead astern through which it may cross (tug.hpp). The rudder takes the rest against what the tugs
//      deliver now (a repositioning or failed tug delivers nothing, so the rudder does not
//      count on it), within the normal force its inflow allows; with no useful inflow
//      (engine stopped or astern at rest: less than rudder_min_moment_fraction of the
//      yaw moment maximum) it is left midships instead of parked hard over, and when the
//      tugs cannot hold the heading either the master gives a kick ahead (kick_step for
//      kick_duration, at most once per kick_interval, the tug easing its pull astern).
//    - speed, when the engine is stopped, the stern tug is down to its hold-back and the
//      ship is still too slow, but even dead slow ahead would outpull the tug's band (a
//      VLCC's dead slow ahead is some 100 t at a creep, more than a stern tug holds): a
//      kick ahead for speed, dead slow ahead for the time that gives the momentum missing,
//      tau = (m + m_x) (u_ref - u) / (X_dsa - P_hold) + t_ramp / 3 with the tug keeping
//      its pull (the hold-back P_hold) through the kick, t_ramp the shaft's run-up to dead
//      slow ahead at the engine's rate (with the thrust ~ n^2 a ramp gives a third of the
//      impulse), within [kick_duration, speed_kick_max], at most once per
//      speed_kick_interval. Dead slow ahead is not given as a trim when it would outrun the
//      tug's band by more than the speed gate before it could be taken back. That is how a master closes the last cables on a
//      tanker held back by a tug.
//    - the tugs' lateral work is not free: a towline tug pulls within its sector about dead
//      astern (stern_tug_max_angle), so a lateral pull Y costs at least |Y| / tan of it astern,
//      whatever the speed asks of the tug. The engine trim leaves the tugs at least that pull
//      (the band [holdback, stern_tug_max_fraction x BP] is laid above it with its own
//      width, and more ahead for it needs no speed error beyond the gate), on the approach
//      only (backing away that pull is the way the ship goes): otherwise the tugs'
//      steering is a brake the speed loop does not know of (measured with the ASD
//      below sharing the yaw work: the approach's limit from ahead 1.02 without this rule,
//      1.16 with it; the single stern tug's limits unchanged to three digits).
//    - a tug on a quarter towline (the ASD on the port quarter chock) stands by on its line
//      and steers only when the centreline stern tugs fail (quarter_tug_standby, the
//      default). With quarter_tug_standby false (`quarter_tug_role = "share"`) it shares
//      the slow yaw work with the stern tug by bollard pull times lever, its pull astern
//      (what it delivers now) taken off what the stern tug holds back, its lateral pull set
//      again once for the yaw its own pull astern gives off the centreline (-y_a X), on
//      the approach and in the hold (a departure keeps it standing by: sharing there moved
//      the study's two-tug departure limits both ways by up to a factor 4, unexplained).
//      Sharing is not the default because it does not widen the window: measured on the
//      bundled study (offrisk limits scenarios/limits/west_africa_spread.toml, stern 75 t
//      + ASD 60 t, approach) on offrisk-engine/8 it gave M 0.97 -> 1.16 from ahead and
//      0.73 -> 0.95 at 30 deg, but on offrisk-engine/9 (the hawser at every stage, the
//      exact cross-flow integral) 1.05 -> 1.00 from ahead and 0.69 -> 0.15 at 30 deg, the
//      approach there passing at M 0.2, 0.7 and 0.9 and missing the point by 30 m at 0.3
//      and 0.5 with 4.7-7.6 flip-backs an hour: a second tug that narrows the window is not
//      a crew's. Standing by, the two-tug window is the one-tug window.
//    - a tug on a towline (stern, centre lead aft) is ordered a bearing from the track, not
//      from the ship's head: the tug stays where it is while the tanker yaws, so its pull
//      along the track restores the heading (approach.cpp turns the order into b each step).
//    - sway is not allocated: every actuator sits at the stern, where sway and yaw are
//      nearly collinear (N/Y of -157 m and -160 m for KVLCC2's rudder and stern tug); the
//      track is kept through the heading, as the LQ gain's cross-track-to-yaw terms do.
// 5. Orders as a human gives them: telegraph steps, rudder in steps of rudder_step, tug
//    force in steps of tug_force_step x bollard pull and direction in steps of
//    tug_direction_step. Every discrete order has hysteresis: it changes only when the
//    wanted setting is more than (1/2 + order_dead_band) of a step from the present one,
//    and then only when that actuator's minimum interval has passed since its last order.
//    A trim of a tug's order is not taken back within take_back_dwell of giving it: its
//    force (or its bearing) moves back the way it came by take_back_steps or less only
//    after that (a tug master asked for "pull 20 %" and then "back to 18 %" a minute later
//    is being hunted); further the same way, or a larger change of mind, at once.
// 6. The drift allowance, as a master reads the set off the chart: a lateral load the
//    internal model does not cancel (sway is not allocated, item 4; leeway, a set the
//    current allowance in the reference misses) makes the ship drift off the track at a
//    steady rate that the LQ's proportional cross-track gain only slows. He lays off a
//    heading allowance chi, learnt from the cross-track offset c of the bow,
//      chi_dot = -c / (T_d^2 u_ref),   |chi| <= drift_max,
//    and steers psi_track + crab + chi. With the heading following, the offset then obeys
//    c_dot = u_ref chi + ..., so the integral's own frequency is 1/T_d whatever the speed.
//    It is learnt only on the approach at u_ref >= drift_min_speed (at a creep a heading
//    moves the bow sideways too slowly to tell), and only while the heading is within
//    drift_max of what is asked (no wind-up through a turn); below that speed it is kept.
// 7. The heading loop when the tugs alone steer (no rudder inflow, item 4): the LQ gain is
//    designed for a yaw moment delivered at once, but a tug's orders come at most every
//    tug_interval, each moved only beyond its hysteresis, and the tug then takes time to
//    deliver: a lag of the order of 30-60 s in a loop whose crossover (about 0.03 rad/s for
//    the bundled tuning) needs it under 15 s. Measured on the bundled ballast approach, the
//    full gain lets a heading swing of +-0.01 deg/s at a creep grow into the tug at full
//    pull and a collision (1 kn of beam wind, Hs 0.1 m, 0.04 kn of current). Scaling the
//    feedback part of the yaw demand (not the feed-forward of the loads) by tug_only_gain
//    lowers the crossover by about sqrt(tug_only_gain) (inertia-dominated at a creep), to
//    where the lag costs little phase. 0.3 (assumption, chosen from the measured weather
//    window: 0.2-0.4 give the same limits within 15 %; 0.5 and 1 collide).
// Pure functions over plain structs; decide() allocates nothing.
#pragma once
#include <array>

#include <Eigen/Core>

#include "engine/tug.hpp"
#include "engine/vessel.hpp"

namespace offrisk::engine {

constexpr int kMaxTugs = 4;

/// Largest heading allowance into the set: the current's crab (approach_phases.cpp) and the
/// drift allowance (item 6) together [rad] (assumption: beyond 45 deg the hull bares its
/// side to the flow and the crab no longer pays).
constexpr double kMaxCrab = 45.0 * kDeg;

/// Tuning of the mooring master. Defaults are assumptions (documented in the scenario
/// file that sets them); the Bryson maxima are the errors and forces he accepts.
struct AutopilotParams {
  Eigen::Matrix<double, 6, 1> max_error;  ///< along [m], across [m], heading [rad], u [m/s], v [m/s], r [rad/s]
  Eigen::Vector3d max_force;              ///< X [N], Y [N], N [N m]
  double design_speed = 1.0;              ///< speed the linear model is built at [m/s]
  double control_interval = 2.0;          ///< the autopilot looks and thinks every ... [s]
  double engine_interval = 30.0;          ///< min time between telegraph orders [s]
  double rudder_interval = 10.0;          ///< min time between rudder orders [s]
  double tug_interval = 20.0;             ///< min time between orders to one tug [s]
  double rudder_step = 0.0;               ///< rudder orders are multiples of this [rad]
  double tug_force_step = 0.1;            ///< tug force orders are multiples of this x bollard pull [-]
  double tug_direction_step = 0.0;        ///< tug direction orders are multiples of this [rad]
  double stern_tug_holdback = 0.0;        ///< minimum pull of a stern tug while made fast [N]
  double hold_tug_holdback = 0.0;         ///< its minimum pull while connected (holding) [N]
  double stern_tug_max_angle = 0.0;       ///< largest angle of a stern tug's pull off dead astern [rad]
  double hold_tug_max_angle = 0.0;        ///< the same while holding [rad]
  double tug_side_change_fraction = 0.0;  ///< a stern tug is sent to the other quarter only for more lateral pull than this x BP [-]
  double surge_filter_time = 60.0;        ///< low-pass time constant of the surge demand: the speed loop is slower than the track loop [s]
  double tug_yaw_filter_time = 45.0;      ///< low-pass time constant of the yaw moment given to the tugs [s]
  double tug_yaw_dead_zone = 0.1;         ///< yaw moment the tugs are not asked for, x max yaw moment [-]
  double rudder_dead_band = 0.2;          ///< the same for the rudder, the fine and quick actuator [steps]
  double tug_direction_dead_band = 1.0;   ///< the same for a tug's direction: a new bearing only for 1.5 steps off [steps]
  double order_dead_band = 0.5;           ///< hysteresis of every discrete order, beyond half a step [steps]
  double engine_dwell = 60.0;             ///< a wanted telegraph change must persist this long [s]
  double reversal_dwell = 180.0;          ///< ... this long when it reverses the shaft [s]
  double stern_tug_max_fraction = 0.6;    ///< the stern tug's pull astern above which the engine is eased [-] of BP
  double rudder_min_moment_fraction = 0.05;  ///< rudder left midships when its yaw moment capacity is below this x max yaw moment [-]
  double rudder_min_inflow = 0.5;         ///< inflow speed below which the rudder's inflow angle is faded out [m/s]
  double side_change_dwell = 180.0;       ///< ... and only when it has been wanted there this long [s]
  double take_back_dwell = 180.0;         ///< a tug's trim is not taken back (its force or bearing moved back the way it came) sooner than this [s]
  double take_back_steps = 2.0;           ///< ... a trim being a move of at most this many steps [steps]
  double hold_closing_speed = 0.05;       ///< held on the hawser, the engine goes astern only while closing faster than this [m/s]
  int kick_step = 2;                      ///< telegraph steps above stop of a kick ahead (2: slow ahead) [-]; 0: no kicks
  double kick_duration = 30.0;            ///< [s]
  double kick_interval = 1800.0;          ///< least time between kicks [s] (a kick is an A -> B -> A order)
  double kick_heading_error = 5.0 * kDeg; ///< a kick is given only for a heading error above this [rad]
  double speed_kick_interval = 600.0;     ///< least time between kicks ahead for speed [s]
  double speed_kick_max = 150.0;          ///< longest kick ahead for speed [s] (the shortest is kick_duration)
  double drift_time = 400.0;              ///< time constant T_d of the drift allowance (item 6) [s]; 0: none
  double drift_max = 15.0 * kDeg;         ///< largest drift allowance [rad]
  double drift_min_speed = 0.05;          ///< below this speed asked for, the allowance is kept, not learnt [m/s]
  double tug_only_gain = 0.3;             ///< fraction of the LQ's yaw gain used when the tugs alone steer (item 7) [-]
  bool quarter_tug_standby = true;        ///< a tug on a quarter towline stands by while a centreline stern tug works (item 4); false: it shares the yaw work
};

/// The precomputed controller: the LQ gain and the damping of the linear model.
struct AutopilotDesign {
  Eigen::Matrix<double, 3, 6> K = Eigen::Matrix<double, 3, 6>::Zero();
  Eigen::Matrix3d D = Eigen::Matrix3d::Zero();  ///< linear damping the design assumed [N s/m, ...]
  double riccati_residual = 0.0;
};

/// What the mooring master has ordered, and when.
struct AutopilotState {
  int telegraph = telegraph_index(Telegraph::kStop);  ///< index into Engine::telegraph_rps
  double rudder = 0.0;                                ///< ordered rudder angle [rad]
  std::array<TugOrder, kMaxTugs> tug{};
  double last_engine = -1e9, last_rudder = -1e9;      ///< time of the last order [s]
  std::array<double, kMaxTugs> last_tug{{-1e9, -1e9, -1e9, -1e9}};
  std::array<double, kMaxTugs> side_change_since{};  ///< since when a tug has been wanted on its other quarter [s]
  std::array<double, kMaxTugs> tug_force_way{};      ///< the way (+1, -1) each tug's force order last moved, 0: not yet
  std::array<double, kMaxTugs> tug_force_moved{{-1e9, -1e9, -1e9, -1e9}};  ///< ... and when [s]
  std::array<double, kMaxTugs> tug_turn_way{};       ///< the way each tug's bearing order last turned
  std::array<double, kMaxTugs> tug_turn_moved{{-1e9, -1e9, -1e9, -1e9}};   ///< ... and when [s]
  double last_control = -1e9;
  double surge_demand = 0.0;                          ///< low-pass filtered X demand [N]
  double yaw_demand = 0.0;                            ///< low-pass filtered N demand for the tugs [N m]
  bool filters_started = false;
  int engine_want = 0;                                ///< the telegraph change wanted now: -1, 0, +1 step
  double engine_want_since = 0.0;                     ///< since when it has been wanted [s]
  int last_direction = 0;                             ///< sign of the last ahead/astern order (0: none yet)
  double kick_until = -1e9, last_kick = -1e9;         ///< a kick ahead in progress ends at ... [s]
  int kick_return = 0;                                ///< the telegraph step to return to after the kick
  bool kick_for_heading = false;                      ///< the kick in progress is for the heading (rudder hard over), not for speed
  double last_speed_kick = -1e9;                      ///< time of the last kick ahead for speed [s]
  double drift_allowance = 0.0;                       ///< heading allowance learnt from the cross-track drift [rad]
};

/// Inputs of one decision.
struct AutopilotInput {
  const Vessel* vessel = nullptr;
  const Tug* tugs = nullptr;        ///< nullable when n_tugs == 0
  const TugState* tug_states = nullptr;
  int n_tugs = 0;
  bool tugs_fast = false;           ///< false before the tugs are made fast: they get no orders
  bool holding = false;             ///< connected: the stern tug holds back harder and more in line
  State x;                          ///< ship state
  Eigen::Matrix<double, 6, 1> error;  ///< e in the track frame (see file comment)
  double speed_ref = 0.0;           ///< u_ref, the speed asked for along the track [m/s]
  double heading_off_track = 0.0;   ///< psi - psi_track [rad]: the orders to a tug on a towline are bearings from the track
  Environment env;
  double time = 0.0;                ///< [s]
};

/// Builds the LQ design from the vessel's linear low-speed model. Returns false (and
/// leaves d unchanged) when the Riccati equation has no stabilising solution.
bool design_autopilot(const Vessel& v, const AutopilotParams& p, AutopilotDesign& d);

/// One decision: updates s with the orders given at in.time (if the control interval has
/// passed). Pure apart from s; no allocation.
void decide(const AutopilotParams& p, const AutopilotDesign& d, const AutopilotInput& in,
            AutopilotState& s) noexcept;

/// Shaft speed [rev/s] at which the propeller gives the surge force x_force [N] at inflow
/// u_p [m/s], within [full astern, full ahead] of the telegraph.
double rps_for_surge_force(const Vessel& v, double u_p, double x_force) noexcept;

}  // namespace offrisk::engine
