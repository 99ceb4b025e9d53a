#pragma once
/// \file
/// Zonal Legendre fits of gridded maps (model.md §6, option 3 "coefficient source"): each
/// month's zonal means z(lat) are fitted to Σ_{n=0..N} x_n P_n(sin lat) by cos-lat weighted least
/// squares. The "map-zonal" flux model (knocke.hpp) averages the fit over the visible cap with
/// the general <P_n>_cap of §6.

#include <sailforce/earth/maps.hpp>

#include <string>
#include <vector>

namespace sailforce::earth {

/// Legendre polynomial P_n(x), n ≥ 0 (three-term recurrence).
double legendre_p(int n, double x);

/// Σ_n coefficients[n]·P_n(x).
double legendre_series(const std::vector<double>& coefficients, double x);

/// Zonal (longitude) means of one month, one per row (cells of a row have equal area, so this
/// is the area-weighted zonal mean).
std::vector<double> zonal_means(const EarthMap& map, int month);

/// Weighted least-squares fit of values(lat) ≈ Σ_{n=0..degree} x_n P_n(sin lat).
/// \param lat_rad   sample latitudes [rad]
/// \param values    samples
/// \param weights   non-negative weights (cos lat for area weighting)
/// \return x_0 … x_degree. Throws std::invalid_argument for mismatched sizes or fewer than
///         degree + 1 positively weighted samples.
std::vector<double> fit_legendre(const std::vector<double>& lat_rad, const std::vector<double>& values,
                                 const std::vector<double>& weights, int degree);

/// Per-month Legendre coefficients of a map's zonal means (degree N, cos-lat weights).
class ZonalFitSeries {
 public:
  /// \param coefficients one vector of degree + 1 coefficients per month (1 or 12 months).
  /// \param rms_residual per-month cos-lat weighted RMS residual of the fit (may be empty).
  ZonalFitSeries(std::string quantity, std::string units, int degree, std::vector<std::vector<double>> coefficients,
                 std::vector<double> rms_residual = {});

  const std::string& quantity() const { return quantity_; }  ///< "olr", "albedo", ...
  const std::string& units() const { return units_; }        ///< of the coefficients
  int degree() const { return degree_; }
  int nmonths() const { return static_cast<int>(coefficients_.size()); }
  const std::vector<double>& coefficients(int month) const { return coefficients_[month]; }
  /// Cos-lat weighted RMS of (zonal mean − fit) for one month (0 when not given).
  double rms_residual(int month) const;

  /// Coefficients at fractional month f (fractional_month_from_utc_seconds), blended between
  /// months like the maps (month_blend).
  std::vector<double> coefficients_at(double fractional_month,
                                      TimeInterpolation mode = TimeInterpolation::kLinear) const;
  /// Same at a UTC epoch (UTC seconds since 2000-01-01T12:00:00 UTC).
  std::vector<double> coefficients_at_utc(double t_utc_s, TimeInterpolation mode = TimeInterpolation::kLinear) const;
  /// Fitted zonal value of one month at sin(lat).
  double evaluate(int month, double sin_lat) const;

 private:
  std::string quantity_;
  std::string units_;
  int degree_;
  std::vector<std::vector<double>> coefficients_;
  std::vector<double> rms_;
};

/// Fits every month of `map` (degree ≥ 0, default 2: x0 + x1 P1 + x2 P2).
ZonalFitSeries fit_zonal_series(const EarthMap& map, int degree = 2);

}  // namespace sailforce::earth
