#include <sailforce/earth/zonal_fit.hpp>

#include <Eigen/Dense>

#include <cmath>
#include <stdexcept>

namespace sailforce::earth {
namespace {
constexpr double kDeg = 3.14159265358979323846 / 180.0;
}

double legendre_p(int n, double x) {
  if (n < 0) throw std::invalid_argument("legendre_p: negative degree");
  if (n == 0) return 1.0;
  double p0 = 1.0, p1 = x;
  for (int k = 2; k <= n; ++k) {
    const double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
    p0 = p1;
    p1 = p2;
  }
  return p1;
}

double legendre_series(const std::vector<double>& c, double x) {
  if (c.empty()) return 0.0;
  double sum = c[0];
  double p0 = 1.0, p1 = x;
  for (std::size_t n = 1; n < c.size(); ++n) {
    if (n >= 2) {
      const double p2 = ((2.0 * n - 1) * x * p1 - (n - 1.0) * p0) / static_cast<double>(n);
      p0 = p1;
      p1 = p2;
    }
    sum += c[n] * p1;
  }
  return sum;
}

std::vector<double> zonal_means(const EarthMap& map, int month) {
  if (month < 0 || month >= map.nmonths())
    throw std::out_of_range("zonal_means: month " + std::to_string(month) + " of " + std::to_string(map.nmonths()));
  std::vector<double> z(map.nlat());
  const double* m = map.month_data(month);
  for (int i = 0; i < map.nlat(); ++i) {
    double s = 0.0;
    for (int j = 0; j < map.nlon(); ++j) s += m[static_cast<std::size_t>(i) * map.nlon() + j];
    z[i] = s / map.nlon();
  }
  return z;
}

std::vector<double> fit_legendre(const std::vector<double>& lat_rad, const std::vector<double>& values,
                                 const std::vector<double>& weights, int degree) {
  const std::size_t n = lat_rad.size();
  if (degree < 0) throw std::invalid_argument("fit_legendre: negative degree");
  if (values.size() != n || weights.size() != n)
    throw std::invalid_argument("fit_legendre: latitudes, values and weights differ in size");
  std::size_t used = 0;
  for (double w : weights) {
    if (!(w >= 0.0)) throw std::invalid_argument("fit_legendre: negative or NaN weight");
    used += w > 0.0;
  }
  if (used < static_cast<std::size_t>(degree) + 1)
    throw std::invalid_argument("fit_legendre: fewer weighted samples than coefficients");
  // Rows scaled by √w: min Σ w (v − Σ x P)² as an ordinary least-squares problem; QR keeps the
  // conditioning of the Legendre basis instead of squaring it in normal equations.
  Eigen::MatrixXd a(n, degree + 1);
  Eigen::VectorXd b(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double s = std::sqrt(weights[i]);
    const double x = std::sin(lat_rad[i]);
    for (int k = 0; k <= degree; ++k) a(i, k) = s * legendre_p(k, x);
    b(i) = s * values[i];
  }
  const Eigen::VectorXd sol = a.colPivHouseholderQr().solve(b);
  return std::vector<double>(sol.data(), sol.data() + sol.size());
}

ZonalFitSeries::ZonalFitSeries(std::string quantity, std::string units, int degree,
                               std::vector<std::vector<double>> coefficients, std::vector<double> rms_residual)
    : quantity_(std::move(quantity)),
      units_(std::move(units)),
      degree_(degree),
      coefficients_(std::move(coefficients)),
      rms_(std::move(rms_residual)) {
  if (degree_ < 0) throw std::invalid_argument("ZonalFitSeries: negative degree");
  if (coefficients_.size() != 1 && coefficients_.size() != 12)
    throw std::invalid_argument("ZonalFitSeries: need 1 or 12 months of coefficients, got " +
                                std::to_string(coefficients_.size()));
  for (const auto& c : coefficients_) {
    if (c.size() != static_cast<std::size_t>(degree_) + 1)
      throw std::invalid_argument("ZonalFitSeries: a month has " + std::to_string(c.size()) + " coefficients, degree " +
                                  std::to_string(degree_) + " needs " + std::to_string(degree_ + 1));
    for (double x : c)
      if (!std::isfinite(x)) throw std::invalid_argument("ZonalFitSeries: coefficient not finite");
  }
  if (!rms_.empty() && rms_.size() != coefficients_.size())
    throw std::invalid_argument("ZonalFitSeries: residuals and months differ in count");
}

double ZonalFitSeries::rms_residual(int month) const {
  return rms_.empty() ? 0.0 : rms_.at(static_cast<std::size_t>(month));
}

std::vector<double> ZonalFitSeries::coefficients_at(double f, TimeInterpolation mode) const {
  const MonthBlend b = month_blend(f, nmonths(), mode);
  std::vector<double> c = coefficients_[b.month0];
  if (b.weight1 != 0.0) {
    const auto& c1 = coefficients_[b.month1];
    for (std::size_t k = 0; k < c.size(); ++k) c[k] = (1 - b.weight1) * c[k] + b.weight1 * c1[k];
  }
  return c;
}

std::vector<double> ZonalFitSeries::coefficients_at_utc(double t_utc_s, TimeInterpolation mode) const {
  return coefficients_at(fractional_month_from_utc_seconds(t_utc_s), mode);
}

double ZonalFitSeries::evaluate(int month, double sin_lat) const {
  return legendre_series(coefficients_.at(static_cast<std::size_t>(month)), sin_lat);
}

ZonalFitSeries fit_zonal_series(const EarthMap& map, int degree) {
  std::vector<double> lat(map.nlat()), w(map.nlat());
  for (int i = 0; i < map.nlat(); ++i) {
    lat[i] = map.latitude_deg(i) * kDeg;
    w[i] = std::cos(lat[i]);
  }
  std::vector<std::vector<double>> coeffs;
  std::vector<double> rms;
  for (int m = 0; m < map.nmonths(); ++m) {
    const std::vector<double> z = zonal_means(map, m);
    coeffs.push_back(fit_legendre(lat, z, w, degree));
    double s = 0.0, sw = 0.0;
    for (int i = 0; i < map.nlat(); ++i) {
      const double r = z[i] - legendre_series(coeffs.back(), std::sin(lat[i]));
      s += w[i] * r * r;
      sw += w[i];
    }
    rms.push_back(std::sqrt(s / sw));
  }
  return ZonalFitSeries(map.header().quantity, map.header().units, degree, std::move(coeffs), std::move(rms));
}

}  // namespace sailforce::earth
