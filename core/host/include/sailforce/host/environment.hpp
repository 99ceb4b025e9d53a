#pragma once
/// \file
/// The host's environment for one propagation: Sun position, Earth rotation and shadow, cheap to
/// evaluate at every right-hand-side call.

#include <sailforce/astro/earth_rotation.hpp>
#include <sailforce/astro/sun.hpp>
#include <sailforce/astro/utc_offsets.hpp>
#include <sailforce/config.hpp>

#include <Eigen/Core>

#include <array>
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

/// Sun position tabulated once per propagation so that an evaluation costs nanoseconds instead of
/// a full ephemeris call: nodes every `step_s` (6 h by default) over the arc and, per interval,
/// the degree-7 polynomial through the 8 nodes around it (Lagrange, stored as coefficients in the
/// interval's centred time, Horner per call). The Sun moves 1° per day and the Earth's monthly
/// wobble about the Earth–Moon barycentre is 3e-5 of the distance: the degree-7 remainder at 6 h
/// is ≈ 1e-16 relative, below the ≈ 6e-14 rounding noise of eraEpv00's series itself, so the table
/// agrees with the ephemeris to that noise (tests/host/test_sun_table.cpp: ≤ 3e-13 relative to
/// ERFA at 1990–2090 epochs for all three ephemerides, measured 6e-14 at 2023 and 1.7e-13 at
/// 2079). 56 ephemeris calls tabulate a 10-day run (the former hourly cubic table took 293).
class SunTable {
 public:
  SunTable() = default;
  /// Tabulates over [t_begin_tt_s, t_end_tt_s] (padded by four nodes each side); outside it the
  /// end intervals' polynomials extrapolate.
  SunTable(astro::SunEphemeris ephemeris, double t_begin_tt_s, double t_end_tt_s, double step_s = 21600.0);
  /// Earth→Sun vector [m], GCRF.
  Eigen::Vector3d position_gcrf_m(double t_tt_s) const;

  static constexpr int kPoints = 8;  ///< nodes per interpolating polynomial (degree kPoints − 1)

 private:
  double t0_ = 0.0, inv_step_ = 1.0 / 21600.0;
  // Interval i covers [t0 + i·step, t0 + (i + 1)·step); coefficients of x⁰ … x⁷, x = local
  // time in steps from the interval's midpoint (|x| ≤ 1/2 inside it).
  std::vector<std::array<Eigen::Vector3d, kPoints>> coeffs_;
};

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
