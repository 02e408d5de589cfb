// Continuous collision detection between the tanker and a fixed obstacle (the facility's
// outline or its domain), and the impact velocity and energy at the first contact
// (docs/physics.md §5, docs/physics.md §8 "Collision energy").
//
// Motion over one step. The tanker's outline body_b (frame b, origin at midship) moves
// from pose (p0, ψ0) to (p1, ψ1); in between the pose is interpolated linearly in
// position and heading, the heading the shortest way round:
//     p(τ) = p0 + τ Δp,  ψ(τ) = ψ0 + τ Δψ,  Δψ = wrap(ψ1 − ψ0),  τ in [0, 1].
// (The integrator's true path between the two states is not this line, but differs from
// it by O(dt²) — centimetres at a 0.5 s step.)
//
// Algorithm: conservative advancement (Mirtich 1996, "Impulse-based dynamic simulation
// of rigid body systems", ch. 3), then bisection.
// - Every point q_b of the outline moves in n as q(τ) = p(τ) + R(ψ(τ)) q_b, so
//       |dq/dτ| <= |Δp| + |Δψ| R_max = S,   R_max = max |q_b| (about midship),
//   and the distance d(τ) between the two polygons falls at most at rate S. From a
//   separated pose at τ no contact can occur before τ + d(τ)/S.
// - Each advance is (d + 2 ε)/S with ε = kContactTolerance. The extra 2ε/S bounds the
//   number of iterations (<= S/2ε + 1 even for a tanker sliding along the obstacle) and
//   can only miss a touch that goes less than ε deep and ends within the advance.
//   Contacts deeper than ε are always found: no contact falls between two steps,
//   whatever the speed and the step (e.g. a corner cut at 3 m/s with dt = 2 s).
// - The first pose found overlapping brackets the contact with the last separated one;
//   bisection narrows the bracket to kContactTimeResolution of the step.
// - Far from the obstacle one O(N + M) bounding-circle test settles the step.
// Cost per step: one test when far; near the obstacle a few O(N M) distance evaluations
// plus ~20 overlap tests when a contact is found.
//
// Impact (DNV-RP-C204 (2010) §3; docs/physics.md §8): the velocity of the tanker's material
// point at the contact, v_P = v_mid + ω × (P − p_mid), its component v_n along −n into
// the obstacle (n the unit normal OUT of the obstacle), and the energy to be absorbed
//     E = ½ (m + a m) v_n²,  a = 0.4 sideways, 0.1 bow or stern (added-mass factor).
// Frames: n = earth NED (x north, y east), ψ clockwise from north; b at midship.
// Units: SI (m, s, kg, J, rad).
#pragma once
#include <optional>

#include "engine/geometry.hpp"
#include "engine/vessel.hpp"

namespace offrisk::engine {

/// Penetration below which a brief touch may be missed [m] (see the file comment):
/// 1 mm, far below the accuracy of any manoeuvring prediction, far above round-off.
constexpr double kContactTolerance = 1e-3;
/// Width of the final bracket on the contact time, as a fraction of the step [-].
constexpr double kContactTimeResolution = 1e-6;

/// Position of the body frame's origin (midship) [m] in n and heading ψ [rad].
struct Pose {
  Point p_n{0.0, 0.0};
  double psi = 0.0;
};

/// The pose of a vessel state [x_n, y_n, ψ, ...].
Pose pose_of(const State& x) noexcept;

/// The first contact within a step.
struct Contact {
  double tau = 0.0;          ///< fraction of the step [0, 1] at which contact occurs: the last
                             ///< separated instant, within kContactTimeResolution of the touch
  Point point_n{0.0, 0.0};   ///< the touching point on the tanker's outline [m], n
  Point normal_n{1.0, 0.0};  ///< unit normal OUT of the obstacle at the contact, n
};

/// Mutable buffers of first_contact(): the outline placed in n. One per thread (and per
/// obstacle if interleaved calls should never resize). Sized by prepare(); if not, the
/// first call sizes it (one allocation), and no call allocates afterwards.
struct ContactWorkspace {
  Polygon body_n;
};

/// Sizes ws for the outline body_b. Allocates.
void prepare(ContactWorkspace& ws, const Polygon& body_b);

/// Earliest contact between body_b (outline in b) moving from `from` to `to` and the
/// fixed obstacle_n (polygon in n) during the step, or nullopt if they stay apart.
/// If they already overlap at `from`, returns tau = 0 with an approximate point (a
/// crossing of the boundaries, else a vertex inside) and the normal of the obstacle's
/// edge there. Pure apart from ws; noexcept; no allocation once ws is sized.
std::optional<Contact> first_contact(const Polygon& body_b, const Pose& from, const Pose& to,
                                     const Polygon& obstacle_n, ContactWorkspace& ws) noexcept;

/// Distance [m] between body_b placed at `pose` and obstacle_n; 0 when they overlap.
/// No allocation once ws is sized.
double outline_distance(const Polygon& body_b, const Pose& pose, const Polygon& obstacle_n,
                        ContactWorkspace& ws) noexcept;

/// The state at fraction tau of a step from a to b: linear in every component, the
/// heading the shortest way round (the interpolation first_contact assumes).
State interpolate_state(const State& a, const State& b, double tau) noexcept;

/// Speeds of the tanker's material point at a contact.
struct ImpactVelocity {
  double speed = 0.0;         ///< |v_P| [m/s], over ground
  double normal_speed = 0.0;  ///< v_n = max(0, −v_P · n) [m/s], towards the obstacle
};

/// Velocity at point_n [m, n] of the tanker in state x (velocities over ground in b at
/// midship): v_P = R(ψ)(u, v) + r e_z × (P − p_mid), i.e. + r (−Δy, Δx) in n (z down:
/// r > 0 moves the bow to starboard). normal_n: unit, out of the obstacle.
ImpactVelocity contact_velocity(const State& x, const Point& point_n, const Point& normal_n) noexcept;

/// Added-mass factor a [-] of DNV-RP-C204 for an impact on a tanker heading psi [rad]
/// with contact normal normal_n (unit, out of the obstacle, n). The impulse on the tanker
/// acts along normal_n, so that is the direction its added mass resists: with
/// (d_x, d_y) = R(ψ)^T normal_n in b, the impact is "mainly sideways" when |d_y| > |d_x|
/// (the impulse more than 45° off the ship's axis) and a = 0.4, otherwise "bow or stern"
/// and a = 0.1. The 45° switch is our reading of "mainly"; the RP gives no blend.
double added_mass_factor(double psi, const Point& normal_n) noexcept;

/// E = ½ (1 + a) m v_n² [J]; mass m [kg], normal speed v_n [m/s], factor a [-].
double impact_energy(double mass, double normal_speed, double added_mass_factor) noexcept;

/// Shape of tanker_outline(), fractions of length L and beam B. ASSUMPTION: a generic
/// full-bodied tanker waterline, not any particular hull (the defaults give a waterplane
/// area of ≈ 0.93 L B; full tankers have 0.85-0.95):
/// - parallel midbody of full beam from x = −L/2 + stern_run L to x = L/2 − bow_run L;
/// - bow: a quarter ellipse each side, y = B/2 √(1 − s²), s from 0 at the end of the
///   midbody to 1 at the stem (x = L/2): a blunt, rounded bow;
/// - stern: y = B/2 (1 − (1 − transom) s²), s from 0 at the midbody to 1 at the transom
///   (x = −L/2), ending in a flat transom of half-width transom B/2.
/// The outline is convex and positively oriented (geometry.hpp).
struct TankerShape {
  double bow_run = 0.15;    ///< length of the bow taper / L [-], in (0, 0.5)
  double stern_run = 0.20;  ///< length of the stern taper / L [-], in (0, 0.5), bow_run + stern_run < 1
  double transom = 0.6;     ///< transom half-width / (B/2) [-], in (0, 1]
  int bow_segments = 8;     ///< polygon edges per side of the bow, >= 1
  int stern_segments = 4;   ///< polygon edges per side of the stern run, >= 1
};

/// A ship-shaped outline in b (origin at midship, x forward, y starboard) of overall
/// length `length` [m] (give L_pp when only that is known: the outline then ends at the
/// perpendiculars) and beam [m]. Allocates.
Polygon tanker_outline(double length, double beam, const TankerShape& shape = {});

}  // namespace offrisk::engine
