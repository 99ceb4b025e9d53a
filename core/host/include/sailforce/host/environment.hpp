#pragma once
/// \file
/// The host's environment for one propagation: Sun position, Earth rotation and shadow, cheap to
/// evaluate at every right-hand-side call.

#include <sailforce/astro/earth_rotation.hpp>
#include <sailforce/astro/sun.hpp>
#include <sailforce/astro/utc_offsets.hpp>
#include <sailforce/config.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <memory>
#include <string_view>
#include <vector>

namespace sailforce::host {

/// The shadow factor ν every model reads from EvalContext::sun_fraction ([environment] shadow):
/// the one setting for the Earth's shadow, applied by whichever models scale with sunlight.
enum class Shadow {
  kConicalHard,  ///< "conical-hard": ν = 1 outside the penumbra cone, 0 inside (the paper's; default)
  kConical,      ///< "conical": ν = the visible fraction of the solar disk (fractional penumbra)
  kNone,         ///< "none": ν = 1 always, no shadow
};

/// Environment options ([environment] in a scenario).
struct EnvironmentSettings {
  /// "erfa" (eraEpv00) | "almanac" (Astronomical Almanac series, ~0.01°) | "montenbruck-gill"
  astro::SunEphemeris sun_ephemeris = astro::SunEphemeris::kErfaEpv00;
  /// "gmst" | "iau2006" (UT1 ≈ UTC, no polar motion)
  astro::EarthRotationModel earth_rotation = astro::EarthRotationModel::kGmst;
  Shadow shadow = Shadow::kConicalHard;
};

/// The scenario names of each setting, in the order the error messages list them: the one table
/// both the reader (ConfigView::choice) and the outputs (to_string) use.
const std::vector<ChoiceOption<astro::SunEphemeris>>& sun_ephemeris_options();
const std::vector<ChoiceOption<astro::EarthRotationModel>>& earth_rotation_options();
const std::vector<ChoiceOption<Shadow>>& shadow_options();
std::string_view to_string(astro::SunEphemeris e);
std::string_view to_string(astro::EarthRotationModel m);
std::string_view to_string(Shadow s);

/// Sun position tabulated once per propagation (hourly nodes over the arc, cubic Lagrange
/// interpolation) so that an evaluation costs nanoseconds instead of a full ephemeris call. It
/// agrees with the ephemeris to the ephemeris's own rounding noise (tests/host/test_sun_table.cpp:
/// ≤ 3e-13 relative to ERFA and both analytical series at 1990–2090 epochs). A coarser table
/// (6-hourly nodes, degree 7: 5× fewer ephemeris calls, as accurate) is not used: it is not
/// bit-identical, and the 2–3 m it moved a few Fig. 3 cases by, when tried, was the fast grid's
/// integration noise of the time (README, "The fast variant"); it has not been measured since.
class SunTable {
 public:
  SunTable() = default;
  /// Tabulates over [t_begin_tt_s, t_end_tt_s] (padded by two nodes each side). The nodes of the
  /// last few distinct tables are shared within the process (a sweep runs hundreds of cases
  /// from one epoch over one span): the same nodes, bit for bit, computed once.
  SunTable(astro::SunEphemeris ephemeris, double t_begin_tt_s, double t_end_tt_s, double step_s = 3600.0);
  /// Earth→Sun vector [m], GCRF. Inline (below): once per right-hand side.
  Eigen::Vector3d position_gcrf_m(double t_tt_s) const;

  /// Distinct node sets the process keeps for reuse, the most recent first.
  static constexpr std::size_t kSharedTables = 32;

 private:
  double t0_ = 0.0, step_ = 3600.0;
  std::shared_ptr<const std::vector<Eigen::Vector3d>> nodes_;
};

inline Eigen::Vector3d SunTable::position_gcrf_m(double t_tt_s) const {
  // Cubic Lagrange through the four nodes around t. The Sun moves 0.04°/h: with hourly nodes the
  // interpolation error is ~(2π h / 1 yr)⁴ ≈ 1e-13 relative.
  const double u = (t_tt_s - t0_) / step_;
  // Truncation, not floor (≈ 20 instructions of rounding-mode emulation without SSE4.1): the two
  // differ only for u < 0, where the clamp takes both to node 0.
  int i = static_cast<int>(u) - 1;
  const std::vector<Eigen::Vector3d>& nodes = *nodes_;
  i = std::clamp(i, 0, static_cast<int>(nodes.size()) - 4);
  const double x = u - i;  // in [1, 2) normally
  const double l0 = -(x - 1) * (x - 2) * (x - 3) / 6.0, l1 = x * (x - 2) * (x - 3) / 2.0,
               l2 = -x * (x - 1) * (x - 3) / 2.0, l3 = x * (x - 1) * (x - 2) / 6.0;
  return l0 * nodes[i] + l1 * nodes[i + 1] + l2 * nodes[i + 2] + l3 * nodes[i + 3];
}

/// Earth rotation ITRF←GCRF: GMST about z, or the full IAU 2006/2000A matrix (precession-
/// nutation tabulated at the start of the arc, times the Earth rotation angle). GMST takes UTC
/// from TT − UTC tabulated by leap-second interval over [t_ref, t_end] (no calendar conversion
/// per call; the exact ERFA path on leap-second days and outside the span).
class EarthRotation {
 public:
  EarthRotation() = default;
  EarthRotation(astro::EarthRotationModel model, double t_ref_tt_s, double tt_minus_utc_s, double t_end_tt_s);
  Eigen::Matrix3d rot_itrf_from_gcrf(double t_tt_s) const;
  /// A matrix whose third row is the spin axis in GCRF, the same at every epoch of the arc (the
  /// third row of rot_itrf_from_gcrf(t), bit for bit: R3(θ) leaves it alone), for models that
  /// read only the pole (EvalNeeds::kEarthPole).
  const Eigen::Matrix3d& pole_frame() const { return pn_; }

 private:
  bool full_ = false;
  Eigen::Matrix3d pn_ = Eigen::Matrix3d::Identity();  // celestial-to-intermediate (CIO based)
  astro::TtUtcOffsets offsets_;
};

}  // namespace sailforce::host
