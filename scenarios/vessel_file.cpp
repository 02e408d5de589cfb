// Vessel files (TOML, toml++) to engine::Vessel; see vessel_file.hpp and scenarios/README.md.
//
// The reader walks the file once, section by section, with the strict reader of
// scenarios/toml_reader.hpp (every problem collected, unknown keys reported at the end of
// each table). This file holds only the vessel format: which keys, ranges and tables.
#include "scenarios/vessel_file.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include "engine/hull.hpp"
#include "engine/table.hpp"
#include "engine/units.hpp"
#include "scenarios/toml_reader.hpp"

namespace offrisk::scenarios {
namespace {

namespace fs = std::filesystem;
namespace eng = offrisk::engine;
using namespace toml_reader;  // Section, Range, kPositive, ...: the vocabulary of a loader

constexpr Range kFraction{0.0, 1.0, true, false};        // [0, 1): t_P, w_P0, t_R
constexpr Range kRelativePosition{-1.0, 1.0, true, true};  // x/L along the hull

// ---------------------------------------------------------------------------------------
// tables over a direction, 0..180 deg

/// Reads the abscissa angle_key [deg] and the equally long arrays value_keys, checks that
/// the abscissa lies in [0, 180], is strictly monotonic (increasing; also decreasing when
/// descending_ok) and spans 0 to 180, and returns one table per value key over the angle
/// in radians, ascending.
std::optional<std::vector<eng::Table1d>> read_direction_tables(
    Section& s, std::string_view angle_key, const std::vector<std::string_view>& value_keys,
    bool descending_ok) {
  const auto angle = s.numbers(angle_key, Range{0.0, 180.0, true, true}, 2);
  std::vector<std::optional<std::vector<double>>> values;
  for (std::string_view k : value_keys) values.push_back(s.numbers(k, kAny, 2));
  if (!angle) return std::nullopt;

  // strictly monotonic, in the direction of the first pair (when allowed)
  const std::vector<double>& a = *angle;
  const bool descending = descending_ok && a[1] < a[0];
  bool ok = check_strictly_monotonic(s, angle_key, a, descending);
  const double first = std::min(a.front(), a.back()), last = std::max(a.front(), a.back());
  if (ok && (first != 0.0 || last != 180.0)) {
    s.problem_at(angle_key, fmt::format("does not span the half circle (got {} to {}, expected "
                                        "0 to 180)", first, last));
    ok = false;
  }
  for (std::size_t j = 0; j < value_keys.size(); ++j)
    ok = values[j] && check_same_length(s, angle_key, a.size(), value_keys[j], values[j]->size()) && ok;
  if (!ok) return std::nullopt;

  std::vector<eng::Table1d> tables(value_keys.size());
  for (std::size_t j = 0; j < value_keys.size(); ++j) {
    for (std::size_t i = 0; i < a.size(); ++i) {
      const std::size_t k = descending ? a.size() - 1 - i : i;
      tables[j].x.push_back(a[k] * eng::kDeg);
      tables[j].y.push_back((*values[j])[k]);
    }
  }
  return tables;
}

// ---------------------------------------------------------------------------------------
// sections of the vessel file

/// What the later sections need from the earlier ones.
struct Context {
  eng::HullFamily family = eng::HullFamily::kMmg;
};

void read_particulars(Section& root, const Context& c, eng::Vessel& v) {
  auto s = root.table("particulars", true);
  if (!s) return;
  // plausible upper bounds (issue 18): twice the largest ship built, so that an absurd
  // length is blamed on itself, not on a key compared with it (wind.length_overall_m)
  v.length = s->number("length_pp_m", Range{0.0, 1000.0, false, true}).value_or(0.0);
  v.beam = s->number("beam_m", Range{0.0, 200.0, false, true}).value_or(0.0);
  v.draught = s->number("draught_m", Range{0.0, 100.0, false, true}).value_or(0.0);
  // by the stern positive; both end draughts d -+ trim/2 must stay > 0
  v.trim = s->optional_number("trim_m", v.draught > 0.0
                                            ? Range{-2.0 * v.draught, 2.0 * v.draught, false, false}
                                            : kAny)
               .value_or(0.0);
  v.rho = s->optional_number("water_density_kg_m3", Range{900.0, 1100.0, true, true})
              .value_or(eng::kRhoSeaWater);

  const char* derived = "the abkowitz family derives it from hull.abkowitz m, x_G and I_z";
  if (c.family == eng::HullFamily::kMmg) {
    v.displacement = s->number("displacement_m3", kPositive).value_or(0.0);
    const double half = 0.5 * v.length;
    v.x_g = s->number("x_g_m", v.length > 0.0 ? Range{-half, half, false, false} : kAny)
                .value_or(0.0);
    v.yaw_gyradius = s->number("yaw_radius_of_gyration_m", kPositive).value_or(0.0);
  } else {
    s->forbid("displacement_m3", derived);
    s->forbid("x_g_m", derived);
    s->forbid("yaw_radius_of_gyration_m", derived);
  }

  // exactly one of the two service speed keys
  const auto knots = s->optional_number("service_speed_knots", kPositive);
  const auto mps = s->optional_number("service_speed_mps", kPositive);
  if (s->has("service_speed_knots") && s->has("service_speed_mps")) {
    s->problem_at("service_speed_mps",
                  "given twice (expected service_speed_knots or service_speed_mps, not both)");
  } else if (!s->has("service_speed_knots") && !s->has("service_speed_mps")) {
    s->missing("service_speed_knots", "a number > 0, or service_speed_mps");
  }
  v.service_speed = knots ? *knots * eng::kKnot : mps.value_or(0.0);
  s->finish();
}

struct CoefficientKey {
  const char* key;
  double eng::MmgHull::*field;
};

void read_mmg(Section& hull, eng::Vessel& v) {
  auto s = hull.table("mmg", true);
  if (!s) return;
  // added masses (½ρL²d, ½ρL⁴d) must be >= 0; resistance > 0
  v.mx_prime = s->number("m_x", kNonNegative).value_or(0.0);
  v.my_prime = s->number("m_y", kNonNegative).value_or(0.0);
  v.jz_prime = s->number("J_z", kNonNegative).value_or(0.0);
  v.mmg.R0 = s->number("R_0", kPositive).value_or(0.0);
  static const std::array<CoefficientKey, 16> keys{{
      {"X_vv", &eng::MmgHull::Xvv}, {"X_vr", &eng::MmgHull::Xvr},
      {"X_rr", &eng::MmgHull::Xrr}, {"X_vvvv", &eng::MmgHull::Xvvvv},
      {"Y_v", &eng::MmgHull::Yv}, {"Y_r", &eng::MmgHull::Yr},
      {"Y_vvv", &eng::MmgHull::Yvvv}, {"Y_vvr", &eng::MmgHull::Yvvr},
      {"Y_vrr", &eng::MmgHull::Yvrr}, {"Y_rrr", &eng::MmgHull::Yrrr},
      {"N_v", &eng::MmgHull::Nv}, {"N_r", &eng::MmgHull::Nr},
      {"N_vvv", &eng::MmgHull::Nvvv}, {"N_vvr", &eng::MmgHull::Nvvr},
      {"N_vrr", &eng::MmgHull::Nvrr}, {"N_rrr", &eng::MmgHull::Nrrr},
  }};
  for (const CoefficientKey& k : keys) v.mmg.*(k.field) = s->number(k.key).value_or(0.0);
  s->finish();
}

struct AbkowitzKey {
  const char* key;
  double eng::AbkowitzHull::*field;
};

void read_abkowitz(Section& hull, eng::Vessel& v) {
  auto s = hull.table("abkowitz", true);
  if (!s) return;
  eng::AbkowitzHull& h = v.abkowitz;
  eng::AbkowitzInertia& in = v.abkowitz_inertia;
  h.U0 = s->number("U0_mps", kPositive).value_or(0.0);
  in.nominal_rps = s->number("nominal_rpm", kPositive).value_or(0.0) * eng::kRpm;
  in.m = s->number("m", kPositive).value_or(0.0);
  in.Iz = s->number("I_z", kPositive).value_or(0.0);
  in.xG = s->number("x_G", Range{-0.5, 0.5, false, false}).value_or(0.0);
  // added-mass derivatives: the diagonal ones add inertia, so they are <= 0
  in.Xudot = s->number("X_udot", kNonPositive).value_or(0.0);
  in.Yvdot = s->number("Y_vdot", kNonPositive).value_or(0.0);
  in.Yrdot = s->number("Y_rdot").value_or(0.0);
  in.Nvdot = s->number("N_vdot").value_or(0.0);
  in.Nrdot = s->number("N_rdot", kNonPositive).value_or(0.0);
  using A = eng::AbkowitzHull;
  static const std::array<AbkowitzKey, 40> keys{{
      {"X_u", &A::Xu},     {"X_uu", &A::Xuu},   {"X_uuu", &A::Xuuu}, {"X_vv", &A::Xvv},
      {"X_rr", &A::Xrr},   {"X_dd", &A::Xdd},   {"X_udd", &A::Xudd}, {"X_rv", &A::Xrv},
      {"X_vd", &A::Xvd},   {"X_uvd", &A::Xuvd},
      {"Y_v", &A::Yv},     {"Y_r", &A::Yr},     {"Y_vvv", &A::Yvvv}, {"Y_vvr", &A::Yvvr},
      {"Y_vu", &A::Yvu},   {"Y_ru", &A::Yru},   {"Y_d", &A::Yd},     {"Y_ddd", &A::Yddd},
      {"Y_ud", &A::Yud},   {"Y_uud", &A::Yuud}, {"Y_vdd", &A::Yvdd}, {"Y_vvd", &A::Yvvd},
      {"Y_0", &A::Y0},     {"Y_0u", &A::Y0u},   {"Y_0uu", &A::Y0uu},
      {"N_v", &A::Nv},     {"N_r", &A::Nr},     {"N_vvv", &A::Nvvv}, {"N_vvr", &A::Nvvr},
      {"N_vu", &A::Nvu},   {"N_ru", &A::Nru},   {"N_d", &A::Nd},     {"N_ddd", &A::Nddd},
      {"N_ud", &A::Nud},   {"N_uud", &A::Nuud}, {"N_vdd", &A::Nvdd}, {"N_vvd", &A::Nvvd},
      {"N_0", &A::N0},     {"N_0u", &A::N0u},   {"N_0uu", &A::N0uu},
  }};
  for (const AbkowitzKey& k : keys) h.*(k.field) = s->number(k.key).value_or(0.0);
  s->finish();

  // particulars the series implies (prime system: mass ½ρL³, inertia ½ρL⁵); I'_z is taken
  // about the origin (midship), as it enters Fossen's M_RB there
  const double L = v.length;
  v.displacement = in.m * 0.5 * L * L * L;
  v.x_g = in.xG * L;
  const double k2 = in.m > 0.0 ? in.Iz / in.m - in.xG * in.xG : 0.0;
  v.yaw_gyradius = k2 > 0.0 ? std::sqrt(k2) * L : 0.0;
}

void read_low_speed(Section& hull, const Context& c, eng::Vessel& v) {
  const bool abkowitz = c.family == eng::HullFamily::kAbkowitz;
  auto s = hull.table("low_speed", abkowitz);
  if (!s) {
    // every default
    v.crossflow.cd_lateral = eng::hoerner_cross_flow_cd(v.beam / (2.0 * v.draught));
    v.crossflow.R0 = v.mmg.R0;
    v.crossflow.astern_factor = 1.0;
    v.blend = {0.02 * v.service_speed, 0.06 * v.service_speed, 30.0 * eng::kDeg, 60.0 * eng::kDeg,
               1.0, 2.0};
    return;
  }
  v.crossflow.cd_lateral = s->optional_number("cross_flow_cd", kPositive)
                               .value_or(eng::hoerner_cross_flow_cd(v.beam / (2.0 * v.draught)));
  v.crossflow.R0 = abkowitz ? s->number("R_0", kPositive).value_or(0.0)
                            : s->optional_number("R_0", kPositive).value_or(v.mmg.R0);
  v.crossflow.astern_factor =
      s->optional_number("astern_resistance_factor", Range{1.0, kInf, true, true}).value_or(1.0);

  const auto u_lo = s->optional_number("blend_speed_lo_mps", kNonNegative);
  const auto u_hi = s->optional_number("blend_speed_hi_mps", kPositive);
  const auto b_lo = s->optional_number("blend_drift_lo_deg", Range{0.0, 90.0, true, false});
  const auto b_hi = s->optional_number("blend_drift_hi_deg", Range{0.0, 90.0, false, false});
  const auto r_lo = s->optional_number("blend_rprime_lo", kNonNegative);
  const auto r_hi = s->optional_number("blend_rprime_hi", kPositive);
  const double ulo = u_lo.value_or(0.02 * v.service_speed), uhi = u_hi.value_or(0.06 * v.service_speed);
  const double blo = b_lo.value_or(30.0), bhi = b_hi.value_or(60.0);
  const double rlo = r_lo.value_or(1.0), rhi = r_hi.value_or(2.0);
  check_increasing(*s, "blend_speed_lo_mps", u_lo, "blend_speed_hi_mps", u_hi, ulo, uhi);
  check_increasing(*s, "blend_drift_lo_deg", b_lo, "blend_drift_hi_deg", b_hi, blo, bhi);
  check_increasing(*s, "blend_rprime_lo", r_lo, "blend_rprime_hi", r_hi, rlo, rhi);
  v.blend = {ulo, uhi, blo * eng::kDeg, bhi * eng::kDeg, rlo, rhi};
  s->finish();
}

/// [hull] first, since the family decides what the other sections may contain.
std::optional<Section> read_hull_family(Section& root, Context& c) {
  auto s = root.table("hull", true);
  if (!s) return std::nullopt;
  const auto family = s->choice("family", {"mmg", "abkowitz"});
  if (family) {
    c.family = *family == "abkowitz" ? eng::HullFamily::kAbkowitz : eng::HullFamily::kMmg;
  } else if (s->has("abkowitz") && !s->has("mmg")) {
    c.family = eng::HullFamily::kAbkowitz;  // best guess, to keep the other reports relevant
  }
  return s;
}

void read_hull(Section& hull, const Context& c, eng::Vessel& v) {
  v.family = c.family;
  if (c.family == eng::HullFamily::kMmg) {
    read_mmg(hull, v);
    hull.forbid("abkowitz", "hull.family is \"mmg\"");
  } else {
    read_abkowitz(hull, v);
    hull.forbid("mmg", "hull.family is \"abkowitz\"");
  }
  read_low_speed(hull, c, v);
  hull.finish();
}

void read_propeller(Section& root, eng::Vessel& v) {
  auto s = root.table("propeller", true);
  if (!s) return;
  eng::Propeller& p = v.propeller;
  p.diameter = s->number("diameter_m", kPositive).value_or(0.0);
  if (const auto kt = s->numbers("K_T", kAny, 3, 3)) {
    p.k0 = (*kt)[0];
    p.k1 = (*kt)[1];
    p.k2 = (*kt)[2];
    const toml::array& a = *s->peek("K_T")->as_array();
    if (p.k0 <= 0.0)
      s->doc().add(a[0].source(), s->key_path("K_T[0]"),
                   fmt::format("out of range (got {}, expected k0 > 0: thrust at bollard pull)", p.k0));
    if (p.k2 > 0.0)
      s->doc().add(a[2].source(), s->key_path("K_T[2]"),
                   fmt::format("out of range (got {}, expected k2 <= 0)", p.k2));
  }
  p.thrust_deduction = s->number("thrust_deduction", kFraction).value_or(0.0);
  p.wake_fraction = s->number("wake_fraction", kFraction).value_or(0.0);
  p.x_p_prime = s->number("x_P", kRelativePosition).value_or(0.0);
  p.wake_c1 = s->number("wake_C1", kNonNegative).value_or(0.0);
  p.wake_c2_pos = s->number("wake_C2_positive", kPositive).value_or(1.0);
  p.wake_c2_neg = s->number("wake_C2_negative", kPositive).value_or(1.0);
  s->finish();
}

void read_engine(Section& root, eng::Vessel& v) {
  auto s = root.table("engine", true);
  if (!s) return;
  if (auto t = s->table("telegraph_rpm", true)) {
    // full astern .. full ahead, the order of engine::Telegraph
    static const std::array<const char*, eng::kTelegraphSteps> names{
        "full_astern", "half_astern", "slow_astern", "dead_slow_astern", "stop",
        "dead_slow_ahead", "slow_ahead", "half_ahead", "full_ahead"};
    constexpr int kStop = eng::telegraph_index(eng::Telegraph::kStop);
    std::array<std::optional<double>, eng::kTelegraphSteps> rpm;
    for (int i = 0; i < eng::kTelegraphSteps; ++i) {
      const Range r = i < kStop    ? Range{-kInf, 0.0, true, false}
                      : i == kStop ? Range{0.0, 0.0, true, true}
                                   : Range{0.0, kInf, false, true};
      rpm[static_cast<std::size_t>(i)] = t->number(names[static_cast<std::size_t>(i)], r);
    }
    for (std::size_t i = 1; i < rpm.size(); ++i) {
      if (rpm[i] && rpm[i - 1] && !(*rpm[i] > *rpm[i - 1]))
        t->problem_at(names[i], fmt::format("out of order (got {}, expected > {} = {})", *rpm[i],
                                            t->key_path(names[i - 1]), *rpm[i - 1]));
    }
    for (std::size_t i = 0; i < rpm.size(); ++i) v.engine.telegraph_rps[i] = rpm[i].value_or(0.0) * eng::kRpm;
    t->finish();
  }
  v.engine.rate = s->number("rpm_rate_rpm_per_s", kPositive).value_or(0.0) * eng::kRpm;
  v.engine.reversal_delay = s->number("reversal_delay_s", kNonNegative).value_or(0.0);
  s->finish();
}

void read_rudder(Section& root, const Context& c, eng::Vessel& v) {
  auto s = root.table("rudder", true);
  if (!s) return;
  eng::Rudder& rd = v.rudder;
  rd.max_angle = s->number("max_angle_deg", Range{0.0, 90.0, false, false}).value_or(0.0) * eng::kDeg;
  rd.rate = s->number("rate_deg_per_s", kPositive).value_or(0.0) * eng::kDeg;

  static const std::array<const char*, 12> mmg_keys{
      "area_m2", "height_m", "t_R", "a_H", "x_H", "x_R", "f_alpha", "epsilon", "kappa", "l_R",
      "gamma_R_negative", "gamma_R_positive"};
  if (c.family == eng::HullFamily::kAbkowitz) {
    for (const char* k : mmg_keys)
      s->forbid(k, "hull.family is \"abkowitz\": the series carries its own rudder terms; only "
                   "max_angle_deg and rate_deg_per_s apply");
  } else {
    rd.area = s->number("area_m2", kPositive).value_or(0.0);
    rd.height = s->number("height_m", kPositive).value_or(0.0);
    rd.t_R = s->number("t_R", kFraction).value_or(0.0);
    rd.a_H = s->number("a_H", kNonNegative).value_or(0.0);
    rd.x_H_prime = s->number("x_H", kRelativePosition).value_or(0.0);
    rd.x_R_prime = s->number("x_R", kRelativePosition).value_or(0.0);
    rd.f_alpha = s->number("f_alpha", kPositive).value_or(0.0);
    rd.epsilon = s->number("epsilon", kPositive).value_or(0.0);
    rd.kappa = s->number("kappa", kNonNegative).value_or(0.0);
    rd.l_R_prime = s->number("l_R", kRelativePosition).value_or(0.0);
    rd.gamma_neg = s->number("gamma_R_negative", kNonNegative).value_or(0.0);
    rd.gamma_pos = s->number("gamma_R_positive", kNonNegative).value_or(0.0);
  }
  s->finish();
}

/// The OCIMF coefficient file referenced by [wind] ocimf_table.
void read_ocimf_file(Section& wind, eng::Vessel& v) {
  const auto path = wind.path("ocimf_table", true);
  if (!path) return;
  const Document doc(*path, wind.doc().problems());
  const auto parsed = parse_file(*path, doc, &wind, "ocimf_table");
  if (!parsed) return;

  Section root(doc, *parsed, "");
  root.string("name", true);
  root.string("description", false);
  if (auto ship = root.table("reference_ship", false)) {
    // the ship the coefficients were measured or quoted for (information only: the vessel
    // file carries its own areas)
    ship->number("frontal_area_m2", kPositive);
    ship->number("lateral_area_m2", kPositive);
    ship->number("length_pp_m", kPositive);
    ship->number("draught_m", kPositive);
    ship->finish();
  }
  if (auto w = root.table("wind", true)) {
    if (auto t = read_direction_tables(*w, "angle_from_stern_deg", {"C_X", "C_Y_fore", "C_Y_aft"}, true)) {
      v.wind.ocimf.cx = std::move((*t)[0]);
      v.wind.ocimf.cy_fore = std::move((*t)[1]);
      v.wind.ocimf.cy_aft = std::move((*t)[2]);
    }
    w->finish();
  }
  if (auto cur = root.table("current", false)) {
    // checked but not used by the engine (the hull model gives the current loads)
    cur->number("water_depth_over_draught", Range{1.0, kInf, false, true});
    read_direction_tables(*cur, "angle_from_stern_deg", {"C_X", "C_Y_fore", "C_Y_aft"}, true);
    cur->finish();
  }
  root.finish();
}

void read_wind(Section& root, eng::Vessel& v) {
  auto s = root.table("wind", false);
  if (!s) {
    v.wind.model = eng::WindModel::kNone;
    return;
  }
  const auto model = s->choice("model", {"ocimf", "blendermann", "none"});
  if (!model) return;  // the other keys cannot be judged without it
  eng::WindLoads& w = v.wind;
  if (*model == "none") {
    w.model = eng::WindModel::kNone;
    for (const char* k : {"frontal_area_m2", "lateral_area_m2", "length_overall_m", "ocimf_table", "blendermann"})
      s->forbid(k, "wind.model is \"none\"");
    s->finish();
    return;
  }
  w.frontal_area = s->number("frontal_area_m2", kPositive).value_or(0.0);
  w.lateral_area = s->number("lateral_area_m2", kPositive).value_or(0.0);
  const Range loa = v.length > 0.0 ? Range{v.length, kInf, true, true} : kPositive;
  if (*model == "ocimf") {
    w.model = eng::WindModel::kOcimf;
    w.length_oa = s->optional_number("length_overall_m", loa).value_or(v.length);
    read_ocimf_file(*s, v);
    s->forbid("blendermann", "wind.model is \"ocimf\"");
  } else {
    w.model = eng::WindModel::kBlendermann;
    w.length_oa = s->number("length_overall_m", loa).value_or(0.0);
    s->forbid("ocimf_table", "wind.model is \"blendermann\"");
    if (auto b = s->table("blendermann", true)) {
      eng::BlendermannWind& bw = w.blendermann;
      bw.cd_t = b->number("CD_t", kPositive).value_or(0.0);
      bw.cd_l_bow = b->number("CD_l_bow", kPositive).value_or(0.0);
      bw.cd_l_stern = b->number("CD_l_stern", kPositive).value_or(0.0);
      bw.delta = b->number("delta", Range{0.0, 1.0, true, true}).value_or(0.0);
      bw.kappa = b->number("kappa", kNonNegative).value_or(0.0);
      const double half = 0.5 * w.length_oa;
      bw.s_l = b->number("s_L_m", half > 0.0 ? Range{-half, half, false, false} : kAny).value_or(0.0);
      b->finish();
    }
  }
  s->finish();
}

void read_wave_drift(Section& root, eng::Vessel& v) {
  auto s = root.table("wave_drift", false);
  if (!s) return;  // no table: no drift force
  s->optional_number("reference_peak_period_s", kPositive);  // documents the table only
  if (auto t = read_direction_tables(*s, "chi_deg", {"C_X", "C_Y", "C_N"}, false)) {
    v.drift.cx = std::move((*t)[0]);
    v.drift.cy = std::move((*t)[1]);
    v.drift.cn = std::move((*t)[2]);
  }
  s->finish();
}

/// Groups the problems by file (in order of first appearance) and sorts each group by
/// position, so that they read top to bottom.
/// Reads the vessel file into v; returns every problem found (empty: v is finalized).
std::vector<Problem> read_vessel(const fs::path& path, eng::Vessel& v) {
  std::vector<Problem> problems = read_file(path, [&](Section& root) {
    Context c;
    root.string("name", true);
    root.string("description", false);
    auto hull = read_hull_family(root, c);
    read_particulars(root, c, v);
    if (hull) read_hull(*hull, c, v);
    read_propeller(root, v);
    read_engine(root, v);
    read_rudder(root, c, v);
    read_wind(root, v);
    read_wave_drift(root, v);
  });
  if (problems.empty()) eng::finalize_vessel(v);
  return problems;
}

}  // namespace

engine::Vessel load_vessel(const std::filesystem::path& path) {
  engine::Vessel v;
  std::vector<Problem> problems = read_vessel(path, v);
  if (!problems.empty()) throw InputError(std::move(problems));
  return v;
}

std::vector<Problem> check_vessel_file(const std::filesystem::path& path) {
  engine::Vessel v;
  return read_vessel(path, v);
}

}  // namespace offrisk::scenarios
