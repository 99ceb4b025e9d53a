#include <sailforce/host/environment.hpp>

#include <sailforce/astro/earth_rotation.hpp>
#include <sailforce/astro/sun.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sailforce::host {

const std::vector<ChoiceOption<astro::SunEphemeris>>& sun_ephemeris_options() {
  static const std::vector<ChoiceOption<astro::SunEphemeris>> t = {
      {"erfa", astro::SunEphemeris::kErfaEpv00},
      {"almanac", astro::SunEphemeris::kAlmanac},
      {"montenbruck-gill", astro::SunEphemeris::kMontenbruckGill}};
  return t;
}
const std::vector<ChoiceOption<astro::EarthRotationModel>>& earth_rotation_options() {
  static const std::vector<ChoiceOption<astro::EarthRotationModel>> t = {
      {"gmst", astro::EarthRotationModel::kGmst}, {"iau2006", astro::EarthRotationModel::kIau2006}};
  return t;
}
const std::vector<ChoiceOption<Shadow>>& shadow_options() {
  static const std::vector<ChoiceOption<Shadow>> t = {
      {"conical-hard", Shadow::kConicalHard}, {"conical", Shadow::kConical}, {"none", Shadow::kNone}};
  return t;
}

namespace {
template <class E>
std::string_view name_in(const std::vector<ChoiceOption<E>>& options, E value) {
  for (const auto& o : options)
    if (o.value == value) return o.name;
  return "?";  // not reached: every enumerator has a name in its table
}
}  // namespace

std::string_view to_string(astro::SunEphemeris e) { return name_in(sun_ephemeris_options(), e); }
std::string_view to_string(astro::EarthRotationModel m) { return name_in(earth_rotation_options(), m); }
std::string_view to_string(Shadow s) { return name_in(shadow_options(), s); }

namespace {

// kLagrange[j][k]: the coefficient of x^k in the Lagrange basis polynomial of node j, nodes at
// x_j = j − 3.5 (the 8 nodes around an interval, x = 0 at its midpoint). Built once from the
// product form; every entry is a small rational, so rounding here is at the 1e-16 level.
using LagrangeMatrix = std::array<std::array<double, SunTable::kPoints>, SunTable::kPoints>;
LagrangeMatrix lagrange_monomial_matrix() {
  constexpr int n = SunTable::kPoints;
  constexpr double centre = 0.5 * (n - 1);
  LagrangeMatrix out{};
  for (int j = 0; j < n; ++j) {
    std::array<double, n + 1> poly{};
    poly[0] = 1.0;
    double den = 1.0;
    int deg = 0;
    for (int m = 0; m < n; ++m) {
      if (m == j) continue;
      const double xm = m - centre;
      for (int k = deg + 1; k >= 1; --k) poly[k] = poly[k - 1] - xm * poly[k];  // · (x − x_m)
      poly[0] *= -xm;
      ++deg;
      den *= (j - centre) - xm;
    }
    for (int k = 0; k < n; ++k) out[j][k] = poly[k] / den;
  }
  return out;
}

}  // namespace

SunTable::SunTable(astro::SunEphemeris model, double t_begin_tt_s, double t_end_tt_s, double step_s)
    : t0_(t_begin_tt_s), inv_step_(1.0 / step_s) {
  constexpr int half = kPoints / 2;
  const int intervals = std::max(1, static_cast<int>(std::ceil((t_end_tt_s - t_begin_tt_s) / step_s)));
  // Nodes t0 + k·step for k = −(half − 1) … intervals + half − 1: every interval has its 8.
  std::vector<Eigen::Vector3d> nodes;
  nodes.reserve(static_cast<std::size_t>(intervals + 2 * half - 1));
  for (int k = -(half - 1); k <= intervals + half - 1; ++k)
    nodes.push_back(astro::sun_position_gcrf_m(t0_ + k * step_s, model));
  static const LagrangeMatrix lagrange = lagrange_monomial_matrix();
  coeffs_.resize(static_cast<std::size_t>(intervals));
  for (int i = 0; i < intervals; ++i) {
    auto& c = coeffs_[static_cast<std::size_t>(i)];
    for (int k = 0; k < kPoints; ++k) {
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      for (int j = 0; j < kPoints; ++j) sum += lagrange[j][k] * nodes[static_cast<std::size_t>(i + j)];
      c[k] = sum;
    }
  }
}

Eigen::Vector3d SunTable::position_gcrf_m(double t_tt_s) const {
  const double u = (t_tt_s - t0_) * inv_step_;
  const int last = static_cast<int>(coeffs_.size()) - 1;
  const int i = std::clamp(static_cast<int>(std::floor(u)), 0, last);
  const double x = u - i - 0.5;
  const auto& c = coeffs_[static_cast<std::size_t>(i)];
  Eigen::Vector3d p = c[kPoints - 1];
  for (int k = kPoints - 2; k >= 0; --k) p = p * x + c[k];
  return p;
}

EarthRotation::EarthRotation(astro::EarthRotationModel model, double t_ref_tt_s, double /*tt_minus_utc_s*/,
                             double t_end_tt_s)
    : full_(model == astro::EarthRotationModel::kIau2006) {
  // One day of padding each side (adaptive steps overshoot the end). A span outside the time
  // scales leaves the table empty: every call then takes the exact path, which reports the
  // epoch as before.
  try {
    offsets_ = astro::TtUtcOffsets(t_ref_tt_s - 86400.0, t_end_tt_s + 86400.0);
  } catch (const std::exception&) {
    offsets_ = astro::TtUtcOffsets();
  }
  if (full_) {
    // Precession-nutation moves < 0.002° over a 10-day arc: tabulate it once at the start, then
    // rotate by GMST's fast part at each call. PN = R3(−GMST(t_ref)) · full(t_ref).
    const double theta = astro::gmst_rad(t_ref_tt_s);
    const Eigen::Matrix3d full = astro::rot_itrf_from_gcrf(t_ref_tt_s, astro::EarthRotationModel::kIau2006);
    Eigen::Matrix3d r3;
    r3 << std::cos(theta), std::sin(theta), 0, -std::sin(theta), std::cos(theta), 0, 0, 0, 1;
    pn_ = r3.transpose() * full;
  }
}

Eigen::Matrix3d EarthRotation::rot_itrf_from_gcrf(double t_tt_s) const {
  const double offset_s = offsets_.offset_s_or_negative(t_tt_s);
  const double theta = offset_s >= 0.0 ? astro::gmst_rad_with_offset(t_tt_s, offset_s) : astro::gmst_rad(t_tt_s);
  Eigen::Matrix3d r3;
  r3 << std::cos(theta), std::sin(theta), 0, -std::sin(theta), std::cos(theta), 0, 0, 0, 1;
  return full_ ? Eigen::Matrix3d(r3 * pn_) : r3;
}

}  // namespace sailforce::host
