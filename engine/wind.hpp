// Wind loads on the above-water hull and superstructure (docs/physics.md §2).
//
// Relative wind: the air velocity seen from the ship, v_aw = v_wind - v_ship (ground
// velocity of the ship), with γ the angle the apparent wind comes FROM, relative to the
// bow, positive from starboard (0 = head wind). q = ½ ρ_air V_aw².
//
// Two coefficient models, chosen per vessel:
//  * OCIMF, "Prediction of wind and current loads on VLCCs" (1994) and the Mooring
//    Equipment Guidelines: tables vs θ = 180° - |γ| (angle from the stern):
//        X = C_Xw q A_T,  Y_F = C_YFw q A_L at the forward perpendicular,
//        Y_A = C_YAw q A_L at the aft perpendicular,  Y = Y_F + Y_A,  N = (Y_F - Y_A) L_pp/2.
//    OCIMF's F = C (ρ/7600) V_knots² A [kN] is q A C to 0.5 %; we use q A C exactly.
//  * Blendermann (1994), "Parameter identification of wind loads on ships", J Wind Eng
//    Ind Aerodyn 51, as written by Fossen (2021) eq. (10.44)-(10.48), γ in [0, π]:
//        C_X = -CD_l,AF cos γ / D,  C_Y = CD_t sin γ / D,
//        D = 1 - ½ δ (1 - CD_l/CD_t) sin² 2γ,  CD_l = CD_l,AF A_F / A_L,
//        C_N = (s_L/L_oa - 0.18 (γ - π/2)) C_Y,
//        X = C_X q A_F,  Y = -C_Y q A_L,  N = -C_N q A_L L_oa   (wind from starboard pushes to port)
//    with CD_l,AF the bow value for |γ| < 90° and the stern value beyond.
// Both are mirrored for wind from port. Forces in b at midship [N, N, N m].
#pragma once
#include <Eigen/Core>

#include "engine/table.hpp"

namespace offrisk::engine {

enum class WindModel { kNone, kOcimf, kBlendermann };

/// OCIMF-type tables, abscissa θ from the stern [rad] in [0, π].
struct OcimfWind {
  Table1d cx, cy_fore, cy_aft;  ///< C_Xw, C_YFw, C_YAw [-]
};

/// Blendermann (1994) ship-type coefficients.
struct BlendermannWind {
  double cd_t = 0.0;       ///< CD_t, transverse drag [-]
  double cd_l_bow = 0.0;   ///< CD_l,AF for head winds (γ < 90°) [-]
  double cd_l_stern = 0.0; ///< CD_l,AF for stern winds (γ > 90°) [-]
  double delta = 0.0;      ///< cross-force parameter δ [-]
  double kappa = 0.0;      ///< rolling-moment factor κ [-] (kept for the roll model, unused in 3-DOF)
  double s_l = 0.0;        ///< s_L, centroid of A_L forward of midship [m]
};

/// Wind areas and the chosen coefficient model.
struct WindLoads {
  WindModel model = WindModel::kNone;
  double frontal_area = 0.0;   ///< A_F (OCIMF A_T) [m^2], > 0
  double lateral_area = 0.0;   ///< A_L [m^2], > 0
  double length_oa = 0.0;      ///< L_oa (Blendermann moment arm) [m]
  OcimfWind ocimf;
  BlendermannWind blendermann;
};

/// Wind force [X, Y, N] in b at midship from the apparent wind angle gamma [rad] (coming
/// from, relative to the bow, positive from starboard) and speed V [m/s]; rho_air
/// [kg/m^3]; length_pp [m] is the OCIMF lever of Y_F and Y_A.
Eigen::Vector3d wind_force(const WindLoads& w, double rho_air, double length_pp, double gamma,
                           double speed) noexcept;

}  // namespace offrisk::engine
