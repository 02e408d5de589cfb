// Mean second-order wave drift loads in irregular seas (docs/physics.md §2).
//
//   X = ρ g Hs² L C_X(χ),  Y = ρ g Hs² L C_Y(χ),  N = ρ g Hs² L² C_N(χ)
// with χ the direction the waves come FROM relative to the bow (0 = head seas, positive
// from starboard) and C_* tables over χ in [0, π] for waves from starboard, mirrored for
// waves from port (Y and N change sign). The coefficients are the spectrum-averaged drift
// coefficients of the vessel for a reference peak period; the vessel file says where its
// table came from. First-order (wave-frequency) motions are not modelled: they do not
// decide a collision (docs/physics.md §2). Slowly-varying drift is left for later.
#pragma once
#include <Eigen/Core>

#include "engine/table.hpp"

namespace offrisk::engine {

/// Mean drift coefficient tables, abscissa χ [rad] in [0, π] (waves from starboard).
struct WaveDrift {
  Table1d cx, cy, cn;  ///< C_X, C_Y, C_N [-]
};

/// Mean drift force [X, Y, N] in b at midship [N, N, N m]. chi: relative direction the
/// waves come from [rad] (positive from starboard); hs: significant wave height [m];
/// length: L_pp [m]; rho [kg/m^3]. Zero when the table is empty or hs = 0.
Eigen::Vector3d wave_drift_force(const WaveDrift& w, double rho, double length, double chi,
                                 double hs) noexcept;

}  // namespace offrisk::engine
