#include <sailforce/earth/knocke.hpp>

#include "cos_sin.hpp"
#include "gauss.hpp"

#include <sailforce/radiation/view_factors.hpp>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace sailforce::earth {
namespace {

using detail::gauss_rule;

[[noreturn, gnu::noinline, gnu::cold]] void fail_h(double H, const char* who) {
  throw std::invalid_argument(std::string(who) + ": H = R/r = " + std::to_string(H) + " must be in (0, 1)");
}

// Inline, the message out of line: an evaluation checks H several times (≈ 60 instructions as
// a call that builds its message's frame, two compares inline).
inline void check_h(double H, const char* who) {
  if (!(H > 0.0 && H < 1.0)) [[unlikely]]
    fail_h(H, who);
}

double omega_dt(const KnockeCoefficients& k, double t_utc_s) {
  const double jd = kJulianDateJ2000 + t_utc_s / kSecondsPerDay;
  return kTwoPi * (jd - k.epoch_jd_utc) / k.period_days;
}

// cos ωΔt and sin ωΔt, or (0, 0) without the seasonal terms: one phase for albedo and emissivity.
struct SeasonalPhase {
  double c = 0.0, s = 0.0;
};
// cos_sin_rad: within 1 ulp of libm's pair at a third of sincos's cost (cos_sin.hpp).
SeasonalPhase seasonal_phase(const KnockeCoefficients& k, double t_utc_s, bool seasonal) {
  if (!seasonal) return {};
  const detail::CosSin cs = detail::cos_sin_rad(omega_dt(k, t_utc_s));
  return {cs.cos, cs.sin};
}

std::array<double, 3> albedo_legendre_at(const KnockeCoefficients& k, SeasonalPhase p) {
  return {k.a0, k.c0 + k.c1 * p.c + k.c2 * p.s, k.a2};
}
std::array<double, 3> emissivity_legendre_at(const KnockeCoefficients& k, SeasonalPhase p) {
  return {k.e0, k.k0 + k.k1 * p.c + k.k2 * p.s, k.e2};
}

// Solid-angle radial weight: dΩ ∝ (x − H)/(1 + H² − 2Hx)^{3/2} dx dψ (x = cos γ, r = 1); its
// integral over [H, 1] is J0 = (1 − k)/H² = 1/(1 + k).
double solid_weight(double x, double H) {
  const double l2 = 1.0 + H * H - 2.0 * H * x;
  return (x - H) / (l2 * std::sqrt(l2));
}

// ∫ f(x) w(x) dx over the cap, split at the terminator ring x = sin Ψ, divided by the weight's
// integral. ring(x, partial) is the azimuth mean (1/2π)∫ a·max(0, cos ζ) dψ of the ring at x:
// partial = the ring crosses the terminator (x < sin Ψ), else it is fully lit.
// Quadratic substitutions put the endpoint where the integrand is not analytic in x (the
// terminator ring: (sΨ − x)^{3/2}; the sub-sail point: √(1 − x²)) at t = 0, where it becomes
// polynomial in t.
template <class Ring>
double cap_radial_average(double H, double sP, double cP, CapWeighting wgt, const Ring& ring) {
  const auto& g = gauss_rule<32>();
  const auto weight = [&](double x) { return wgt == CapWeighting::kArea ? 1.0 : solid_weight(x, H); };
  double sum = 0.0;
  if (sP > H) {  // rings x ∈ [H, sΨ] cross the terminator; x = sΨ − (sΨ − H) t²
    const double span = sP - H;
    for (int i = 0; i < 32; ++i) {
      const double t = 0.5 * (g.x[i] + 1.0);
      const double x = sP - span * t * t;
      sum += 0.5 * g.w[i] * 2.0 * span * t * weight(x) * ring(x, true);
    }
  }
  const double lo = std::max(H, sP);
  if (cP > 0.0 && lo < 1.0) {  // fully lit rings x ∈ [lo, 1]; x = 1 − (1 − lo) t²
    const double span = 1.0 - lo;
    for (int i = 0; i < 32; ++i) {
      const double t = 0.5 * (g.x[i] + 1.0);
      const double x = 1.0 - span * t * t;
      sum += 0.5 * g.w[i] * 2.0 * span * t * weight(x) * ring(x, false);
    }
  }
  const double norm = wgt == CapWeighting::kArea ? 1.0 - H : 1.0 / (1.0 + std::sqrt(1.0 - H * H));
  return sum / norm;
}

}  // namespace

std::array<double, 3> knocke_albedo_legendre(const KnockeCoefficients& k, double t_utc_s, bool seasonal) {
  return albedo_legendre_at(k, seasonal_phase(k, t_utc_s, seasonal));
}

std::array<double, 3> knocke_emissivity_legendre(const KnockeCoefficients& k, double t_utc_s, bool seasonal) {
  return emissivity_legendre_at(k, seasonal_phase(k, t_utc_s, seasonal));
}

double knocke_albedo(const KnockeCoefficients& k, double lat_rad, double t_utc_s, bool seasonal) {
  const auto c = knocke_albedo_legendre(k, t_utc_s, seasonal);
  const double s = std::sin(lat_rad);
  return c[0] + c[1] * s + c[2] * 0.5 * (3 * s * s - 1);
}

double knocke_emissivity(const KnockeCoefficients& k, double lat_rad, double t_utc_s, bool seasonal) {
  const auto c = knocke_emissivity_legendre(k, t_utc_s, seasonal);
  const double s = std::sin(lat_rad);
  return c[0] + c[1] * s + c[2] * 0.5 * (3 * s * s - 1);
}

double cap_legendre_factor(int n, double H, CapWeighting weighting) {
  check_h(H, "cap_legendre_factor");
  if (n < 0) throw std::invalid_argument("cap_legendre_factor: negative degree");
  if (n == 0) return 1.0;
  if (weighting == CapWeighting::kArea) {
    if (n == 1) return 0.5 * (1.0 + H);
    if (n == 2) return 0.5 * H * (1.0 + H);
    // (1/(1 − H)) ∫_H^1 P_n dx with ∫P_n = (P_{n+1} − P_{n−1})/(2n + 1).
    return (legendre_p(n - 1, H) - legendre_p(n + 1, H)) / ((2.0 * n + 1.0) * (1.0 - H));
  }
  const double k = std::sqrt((1.0 - H) * (1.0 + H));
  if (n == 1) return ((1.0 + k) + H * (2.0 + k) / (1.0 + k)) / 3.0;
  if (n == 2) return (1.0 + k) * (4.0 * H - k + 3.0 * (2.0 + k) / ((1.0 + k) * (1.0 + k))) / 10.0;
  // J_n = ∫ P_n(x(u)) (k² − u²)/(2H² u) d(ln u) over [ln(1 − H), ln k]: entire in ln u.
  const auto& g = gauss_rule<32>();
  const double s0 = std::log(1.0 - H), s1 = std::log(k);
  const double half = 0.5 * (s1 - s0), mid = 0.5 * (s1 + s0);
  double j = 0.0;
  for (int i = 0; i < 32; ++i) {
    const double u = std::exp(mid + half * g.x[i]);
    const double x = (1.0 + H * H - u * u) / (2.0 * H);
    j += g.w[i] * legendre_p(n, x) * (k * k - u * u) / (2.0 * H * H * u);
  }
  return half * j * (1.0 + k);
}

double cap_average_p1(double sin_lat_s, double H, CapWeighting w) { return sin_lat_s * cap_legendre_factor(1, H, w); }

double cap_average_p2(double sin_lat_s, double H, CapWeighting w) {
  return 0.5 * (3.0 * sin_lat_s * sin_lat_s - 1.0) * cap_legendre_factor(2, H, w);
}

double cap_average_pn(int n, double sin_lat_s, double H, CapWeighting w) {
  return legendre_p(n, sin_lat_s) * cap_legendre_factor(n, H, w);
}

double cap_average_legendre_series(const std::vector<double>& c, double sin_lat_s, double H, CapWeighting w) {
  double sum = 0.0;
  for (std::size_t n = 0; n < c.size(); ++n)
    if (c[n] != 0.0) sum += c[n] * cap_average_pn(static_cast<int>(n), sin_lat_s, H, w);
  return sum;
}

double knocke_cap_infrared_wpm2(const KnockeCoefficients& k, double sin_lat_s, double H, double t_utc_s,
                                double e_sun_wpm2, bool seasonal, CapWeighting w) {
  const auto e = knocke_emissivity_legendre(k, t_utc_s, seasonal);
  return 0.25 * e_sun_wpm2 * (e[0] + e[1] * cap_average_p1(sin_lat_s, H, w) + e[2] * cap_average_p2(sin_lat_s, H, w));
}

double cap_sun_cosine_average(double psi_rad, double H, CapWeighting weighting) {
  const double psi = std::clamp(psi_rad, 0.0, kPi);
  return cap_sun_cosine_average_cs(std::cos(psi), std::sin(psi), H, weighting);
}

namespace {
// The body of cap_sun_cosine_average_cs(), inlined into planetary_flux() (once per right-hand side).
[[gnu::always_inline]] inline double sun_cosine_average_inline(double cP, double sP, double H, CapWeighting weighting) {
  check_h(H, "cap_sun_cosine_average");
  // Ψ ≤ π/2 − γm ⟺ cos Ψ ≥ sin γm = √(1 − H²) (γm = acos H; cos falls on [0, π]): no inverse
  // trig to classify. The average is continuous at both edges, so the branch a rounding puts a
  // point on does not matter.
  const double k = std::sqrt((1.0 - H) * (1.0 + H));
  if (cP >= k) return cP * cap_legendre_factor(1, H, weighting);
  if (cP <= -k) return 0.0;
  if (weighting == CapWeighting::kSolidAngle) {
    const auto ring = [&](double x, bool partial) {
      const double A = cP * x;
      if (!partial) return A;
      const double root = std::sqrt(std::max(0.0, (sP - x) * (sP + x)));  // √(B² − A²)
      return (A * std::atan2(root, -A) + root) / kPi;
    };
    return cap_radial_average(H, sP, cP, weighting, ring);
  }
  // Partial branch (model.md §6): here sΨ > H, so every radicand is positive. Its
  // φ(x) = x·root + asin(x/sΨ) + cΨ x² acos(−x cΨ/(sΨ √(1 − x²))) − |cΨ| atan2(x|cΨ|, root),
  // root = √(sΨ² − x²), at x = H with two first-quadrant arctangents (a quarter of libm's cost
  // each, within 1 ulp of std::atan2) instead of three inverse functions: asin(H/sΨ) =
  // atan2(H, root), and with sΨ² + cΨ² = 1 (the caller's pair) 1 − (H cΨ/(sΨ √(1 − H²)))² =
  // root²/(sΨ²(1 − H²)), so the acos is atan2(root, −H cΨ) = π/2 + sgn(cΨ)·θ with θ =
  // atan2(H|cΨ|, root), the angle of the last term. Better conditioned as well: at the branch's
  // ends root → 0 and the asin and acos arguments reach ±1, where the three-function form lost up
  // to 2.5e-8 (715 km); this one stays within 2e-12 of the exact value from 200 km up
  // (tests/earth/test_cap_averages.cpp).
  const double acP = std::abs(cP);
  const double root = std::sqrt(std::max(0.0, (sP - H) * (sP + H)));
  const double theta = radiation::atan2_first_quadrant(H * acP, root);
  const double phi_h =
      H * root + radiation::atan2_first_quadrant(H, root) + cP * H * H * (0.5 * kPi) - acP * (1.0 - H * H) * theta;
  const double phi_s = 0.5 * kPi + (cP > 0 ? kPi * cP * sP * sP : 0.0) - acP * 0.5 * kPi;
  const double lit_core = cP > 0.0 ? kPi * cP * cP * cP : 0.0;  // Ψ < π/2
  return (lit_core + phi_s - phi_h) / (kTwoPi * (1.0 - H));
}
}  // namespace

double cap_sun_cosine_average_cs(double cP, double sP, double H, CapWeighting weighting) {
  return sun_cosine_average_inline(cP, sP, H, weighting);
}

double cap_albedo_cosine_average_exact(const std::vector<double>& a, const Eigen::Vector3d& r_hat,
                                       const Eigen::Vector3d& sun_hat, const Eigen::Vector3d& pole_hat, double H,
                                       CapWeighting weighting) {
  check_h(H, "cap_albedo_cosine_average_exact");
  const Eigen::Vector3d z = r_hat.normalized();
  const Eigen::Vector3d u = sun_hat.normalized();
  const double cP = std::clamp(z.dot(u), -1.0, 1.0);
  Eigen::Vector3d xa = u - cP * z;
  double sP = xa.norm();
  if (sP < 1e-12) {  // Sun along ±r̂: any x̂ ⊥ r̂ (the integrand is then axisymmetric in ζ)
    xa = z.unitOrthogonal();
    sP = 0.0;
  } else {
    xa /= sP;
  }
  const Eigen::Vector3d ya = z.cross(xa);
  const double px = pole_hat.dot(xa), py = pole_hat.dot(ya), pz = pole_hat.dot(z);
  const int n_full = 2 * static_cast<int>(a.size()) + 8;  // trapezoid exact to degree n_full − 1
  const auto& g = gauss_rule<16>();
  const auto ring = [&](double x, bool partial) {
    const double sg = std::sqrt(std::max(0.0, (1.0 - x) * (1.0 + x)));
    const double A = cP * x, B = sP * sg;
    const auto f = [&](double psi) {
      const double c = std::cos(psi), s = std::sin(psi);
      return legendre_series(a, px * sg * c + py * sg * s + pz * x) * std::max(0.0, A + B * c);
    };
    double mean = 0.0;
    if (!partial) {
      for (int j = 0; j < n_full; ++j) mean += f(kTwoPi * j / n_full);
      return mean / n_full;
    }
    const double root = std::sqrt(std::max(0.0, (sP - x) * (sP + x)));  // √(B² − A²)
    const double psi0 = std::atan2(root, -A);                           // lit for |ψ| < ψ0
    for (int j = 0; j < 16; ++j) mean += g.w[j] * f(psi0 * g.x[j]);
    return mean * psi0 / kTwoPi;
  };
  return cap_radial_average(H, sP, cP, weighting, ring);
}

const char* flux_model_kind_name(FluxModelKind kind) {
  switch (kind) {
    case FluxModelKind::kKnocke:
      return "knocke";
    case FluxModelKind::kConstant:
      return "constant";
    case FluxModelKind::kMapZonal:
      return "map-zonal";
  }
  return "?";
}

void validate_flux_model(const FluxModel& m) {
  if (!(std::isfinite(m.solar_flux_1au_wpm2) && m.solar_flux_1au_wpm2 > 0.0))
    throw std::invalid_argument("planetary flux: solar_flux_1au_wpm2 = " + std::to_string(m.solar_flux_1au_wpm2) +
                                " must be > 0");
  if (m.kind == FluxModelKind::kKnocke && !(m.knocke.period_days > 0.0))
    throw std::invalid_argument("planetary flux: Knocke period_days must be > 0");
  if (m.kind == FluxModelKind::kConstant) {
    if (!(std::isfinite(m.constant_albedo_wpm2) && m.constant_albedo_wpm2 >= 0.0) ||
        !(std::isfinite(m.constant_infrared_wpm2) && m.constant_infrared_wpm2 >= 0.0))
      throw std::invalid_argument(
          "planetary flux \"constant\": albedo and infrared exitances must "
          "be finite and >= 0");
  }
  if (m.kind == FluxModelKind::kMapZonal) {
    if (m.infrared_enabled) {
      if (!m.zonal_olr) throw std::invalid_argument("planetary flux \"map-zonal\": infrared enabled but no OLR fit");
      if (m.zonal_olr->units() != "W/m^2")
        throw std::invalid_argument("planetary flux \"map-zonal\": OLR fit has units \"" + m.zonal_olr->units() +
                                    "\", expected \"W/m^2\"");
    }
    if (m.albedo_enabled) {
      if (!m.zonal_albedo)
        throw std::invalid_argument("planetary flux \"map-zonal\": albedo enabled but no albedo fit");
      if (m.zonal_albedo->quantity() != "albedo")
        throw std::invalid_argument("planetary flux \"map-zonal\": albedo fit is of quantity \"" +
                                    m.zonal_albedo->quantity() + "\", expected \"albedo\"");
    }
  }
}

FluxSplit planetary_flux(const FluxModel& m, const Eigen::Vector3d& r_gcrf_m, const Eigen::Vector3d& r_sun_gcrf_m,
                         double t_utc_s, const Eigen::Matrix3d* rot_itrf_from_gcrf) {
  FluxSplit out;
  if (m.kind == FluxModelKind::kConstant) {
    if (m.albedo_enabled) out.albedo_wpm2 = m.constant_albedo_wpm2;
    if (m.infrared_enabled) out.infrared_wpm2 = m.constant_infrared_wpm2;
    return out;
  }
  const double r = r_gcrf_m.norm();
  if (!(r > kEarthRadius_m))
    throw std::invalid_argument("planetary_flux: |r| = " + std::to_string(r) + " m is not above the Earth's surface");
  const double H = kEarthRadius_m / r;
  const Eigen::Vector3d r_hat = r_gcrf_m / r;
  const Eigen::Vector3d pole =
      rot_itrf_from_gcrf ? Eigen::Vector3d(rot_itrf_from_gcrf->row(2).transpose()) : Eigen::Vector3d::UnitZ();
  const double sin_lat_s = std::clamp(r_hat.dot(pole), -1.0, 1.0);
  const double d_sun = r_sun_gcrf_m.norm();
  if (!(d_sun > 0.0)) throw std::invalid_argument("planetary_flux: zero Sun vector");
  const Eigen::Vector3d sun_hat = r_sun_gcrf_m / d_sun;
  double e_sun = m.solar_flux_1au_wpm2;
  if (m.scale_sun_distance) e_sun *= (kAstronomicalUnit_m / d_sun) * (kAstronomicalUnit_m / d_sun);

  // cos Ψ and sin Ψ of the Sun's angle from the zenith, normalised as a pair (no atan2 and sincos).
  const double c_psi = r_hat.dot(sun_hat), s_psi = r_hat.cross(sun_hat).norm();
  const double cs_norm = std::sqrt(c_psi * c_psi + s_psi * s_psi);  // ≈ 1: no overflow to guard
  const auto sun_cosine_average = [&] {
    return sun_cosine_average_inline(c_psi / cs_norm, s_psi / cs_norm, H, m.weighting);
  };

  if (m.kind == FluxModelKind::kKnocke) {
    // Knocke's series has degree 2: the cap factors F_1, F_2 and one seasonal phase serve both
    // the albedo and the emissivity (no coefficient vector on the heap).
    const SeasonalPhase phase = seasonal_phase(m.knocke, t_utc_s, m.knocke_seasonal);
    const double p1 = cap_average_p1(sin_lat_s, H, m.weighting), p2 = cap_average_p2(sin_lat_s, H, m.weighting);
    if (m.infrared_enabled) {
      const auto e = emissivity_legendre_at(m.knocke, phase);
      out.infrared_wpm2 = 0.25 * e_sun * (e[0] + e[1] * p1 + e[2] * p2);
    }
    if (m.albedo_enabled) {
      const auto a = albedo_legendre_at(m.knocke, phase);
      if (m.albedo_integration == AlbedoCapIntegration::kExactQuadrature) {
        out.albedo_wpm2 =
            e_sun * cap_albedo_cosine_average_exact({a.begin(), a.end()}, r_hat, sun_hat, pole, H, m.weighting);
      } else {
        const double c = sun_cosine_average();
        out.albedo_wpm2 = c == 0.0 ? 0.0 : e_sun * (a[0] + a[1] * p1 + a[2] * p2) * c;
      }
    }
    return out;
  }

  // map-zonal
  if ((m.infrared_enabled && !m.zonal_olr) || (m.albedo_enabled && !m.zonal_albedo))
    throw std::invalid_argument("planetary_flux: \"map-zonal\" without the needed zonal fit");
  const double f = fractional_month_from_utc_seconds(t_utc_s);
  if (m.infrared_enabled)
    out.infrared_wpm2 = cap_average_legendre_series(m.zonal_olr->coefficients_at(f, m.zonal_time_interpolation),
                                                    sin_lat_s, H, m.weighting);
  if (m.albedo_enabled) {
    const std::vector<double> albedo_coeffs = m.zonal_albedo->coefficients_at(f, m.zonal_time_interpolation);
    if (m.albedo_integration == AlbedoCapIntegration::kExactQuadrature) {
      out.albedo_wpm2 = e_sun * cap_albedo_cosine_average_exact(albedo_coeffs, r_hat, sun_hat, pole, H, m.weighting);
    } else {
      const double c = sun_cosine_average();
      out.albedo_wpm2 =
          c == 0.0 ? 0.0 : e_sun * cap_average_legendre_series(albedo_coeffs, sin_lat_s, H, m.weighting) * c;
    }
  }
  return out;
}

}  // namespace sailforce::earth
