#include <sailforce/host/environment.hpp>

#include <sailforce/astro/earth_rotation.hpp>
#include <sailforce/astro/sun.hpp>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <stdexcept>
#include <utility>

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

using SunNodes = std::shared_ptr<const std::vector<Eigen::Vector3d>>;

struct SunNodesKey {
  astro::SunEphemeris model;
  double t0_tt_s, step_s;
  int count;
  bool operator==(const SunNodesKey&) const = default;
};

SunNodes compute_sun_nodes(const SunNodesKey& k) {
  auto nodes = std::make_shared<std::vector<Eigen::Vector3d>>();
  nodes->reserve(static_cast<std::size_t>(k.count));
  for (int i = 0; i < k.count; ++i) nodes->push_back(astro::sun_position_gcrf_m(k.t0_tt_s + i * k.step_s, k.model));
  return nodes;
}

// The nodes are a pure function of the key, so a table built for one case of a sweep serves
// every other case with the same epoch and span (in the Fig. 3 grids, 384 cases per start date).
// Computed outside the lock: two threads that miss together compute the same nodes twice, and
// the second to finish takes the first's (one entry per key).
SunNodes shared_sun_nodes(const SunNodesKey& key) {
  static std::mutex mutex;
  static std::vector<std::pair<SunNodesKey, SunNodes>> recent;  // most recent first
  const auto find = [&]() -> SunNodes {
    for (const auto& [k, nodes] : recent)
      if (k == key) return nodes;
    return nullptr;
  };
  {
    const std::lock_guard<std::mutex> lock(mutex);
    if (SunNodes hit = find()) return hit;
  }
  SunNodes nodes = compute_sun_nodes(key);
  const std::lock_guard<std::mutex> lock(mutex);
  if (SunNodes hit = find()) return hit;
  recent.insert(recent.begin(), {key, nodes});
  if (recent.size() > SunTable::kSharedTables) recent.pop_back();
  return nodes;
}

}  // namespace

SunTable::SunTable(astro::SunEphemeris model, double t_begin_tt_s, double t_end_tt_s, double step_s)
    : t0_(t_begin_tt_s - 2.0 * step_s), step_(step_s) {
  const int n = static_cast<int>(std::ceil((t_end_tt_s - t_begin_tt_s) / step_s)) + 5;
  nodes_ = shared_sun_nodes({model, t0_, step_s, n});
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
