#include <sailforce/radiation/spherical_prp.hpp>

#include <cmath>
#include <stdexcept>
#include <string>

namespace sailforce::radiation {

namespace {

struct Frame {
  CapGeometry geometry;
  Eigen::Vector3d in_plane;  // r̂ − (r̂·n̂) n̂, of length sin α⊕
  double n_dot_r = 0.0;
};

[[noreturn]] void reject_position(double r_m, double earth_radius_m) {
  throw std::domain_error("spherical PRP: sail at |r| = " + std::to_string(r_m) +
                          " m is not above the radiating sphere (R = " + std::to_string(earth_radius_m) + " m)");
}

// k and s are taken from factored / cross-product forms rather than √(1 − x²): near the surface
// (H → 1) and near nadir pointing (α⊕ → 0) those lose half the digits.
inline Frame make_frame(const Eigen::Vector3d& r_m, const Eigen::Vector3d& n_hat, double radius_m) {
  const double r = r_m.norm();
  if (!(r > radius_m)) reject_position(r, radius_m);
  const double inv_r = 1.0 / r;
  const Eigen::Vector3d r_hat = r_m * inv_r;
  Frame f;
  f.n_dot_r = n_hat.dot(r_hat);
  f.in_plane = r_hat - f.n_dot_r * n_hat;
  CapGeometry& g = f.geometry;
  g.h = radius_m * inv_r;
  g.k = std::sqrt((r - radius_m) * (r + radius_m)) * inv_r;
  const double c = std::abs(f.n_dot_r);
  g.c = c > 1.0 ? 1.0 : c;
  const double s = f.in_plane.norm();
  g.s = s > 1.0 ? 1.0 : s;
  return f;
}

inline double pressure_scale(double flux_wpm2, double a_c_mps2) {
  // S/(cσ) = (a_c/2)(S/S_sun), model.md §1.
  return 0.5 * a_c_mps2 * flux_wpm2 / kSolarFlux1Au_wpm2;
}

// Eq. 18 at one frame, into `out`'s parts: inline in both entry points, so that the
// acceleration-only one computes the same sum, operation for operation, and the compiler drops
// the parts it does not return (≈ 60 instructions of stores and copies per call).
inline void evaluate_parts(const Frame& fr, const Eigen::Vector3d& n_hat, const SailResponse& response,
                           double flux_wpm2, double a_c_mps2, SphericalPrp& out) {
  out.front_in = fr.n_dot_r >= 0.0;
  const FaceResponse& in = out.front_in ? response.front : response.back;
  const FaceResponse& ot = out.front_in ? response.back : response.front;
  out.n_out_hat = out.front_in ? n_hat : Eigen::Vector3d(-n_hat);
  out.h_ratio = fr.geometry.h;
  out.cos_view_angle = fr.geometry.k;
  out.cos_pca = fr.geometry.c;
  out.sin_pca = fr.geometry.s;

  const ViewFactors& g = out.factors = view_factors(fr.geometry);
  const double p = pressure_scale(flux_wpm2, a_c_mps2);

  const double normal = (2.0 / 3.0) * (in.specular_normal * g.g_fns_in - ot.specular_normal * g.g_fns_out) +
                        (in.diffuse_normal * g.g_fnd_in - ot.diffuse_normal * g.g_fnd_out);
  // r̃ = 1 gives emission = (1 − r̃)κ = 0 exactly (κ itself guarded in kappa()), §4.6.
  const double emission = in.emission * g.g_fnd_in + ot.emission * g.g_fnd_out;
  out.normal_mps2 = (p * normal) * out.n_out_hat;
  out.emission_mps2 = (p * emission) * n_hat;

  if (fr.geometry.s > kTransversalSinPcaFloor) {
    out.d_hat = fr.in_plane / fr.geometry.s;
    const double transversal = (2.0 / (3.0 * kPi)) * (in.transversal * g.g_ft_in + ot.transversal * g.g_ft_out);
    out.transversal_mps2 = (p * transversal) * out.d_hat;
  }
  out.acceleration_mps2 = out.normal_mps2 + out.emission_mps2 + out.transversal_mps2;
}

}  // namespace

SphericalPrp spherical_prp(const Eigen::Vector3d& r_gcrf_m, const Eigen::Vector3d& n_hat, const SailResponse& response,
                           double flux_wpm2, double a_c_mps2, double earth_radius_m) {
  SphericalPrp out;
  evaluate_parts(make_frame(r_gcrf_m, n_hat, earth_radius_m), n_hat, response, flux_wpm2, a_c_mps2, out);
  return out;
}

Eigen::Vector3d spherical_prp_mps2(const Eigen::Vector3d& r_gcrf_m, const Eigen::Vector3d& n_hat,
                                   const SailResponse& response, double flux_wpm2, double a_c_mps2,
                                   double earth_radius_m) {
  SphericalPrp parts;
  evaluate_parts(make_frame(r_gcrf_m, n_hat, earth_radius_m), n_hat, response, flux_wpm2, a_c_mps2, parts);
  return parts.acceleration_mps2;
}

SphericalPrp spherical_prp(const Eigen::Vector3d& r_gcrf_m, const Eigen::Vector3d& n_hat, const OpticalSail& sail,
                           double flux_wpm2, double a_c_mps2, double earth_radius_m) {
  return spherical_prp(r_gcrf_m, n_hat, sail_response(sail), flux_wpm2, a_c_mps2, earth_radius_m);
}

Eigen::Vector3d ideal_spherical_prp_mps2(const Eigen::Vector3d& r_gcrf_m, const Eigen::Vector3d& n_hat,
                                         double flux_wpm2, double a_c_mps2, double earth_radius_m) {
  const double r = r_gcrf_m.norm();
  if (!(r > earth_radius_m)) reject_position(r, earth_radius_m);
  const double inv_r = 1.0 / r;
  const double n_dot_r = n_hat.dot(r_gcrf_m) * inv_r;
  CapGeometry g;
  g.h = earth_radius_m * inv_r;
  g.k = std::sqrt((r - earth_radius_m) * (r + earth_radius_m)) * inv_r;
  const double c = std::abs(n_dot_r);
  g.c = c > 1.0 ? 1.0 : c;
  // Only s² enters G_FNS (case a) and only through c (case b), so √((1 − c)(1 + c)) suffices.
  g.s = std::sqrt((1.0 - g.c) * (1.0 + g.c));
  const SpecularViewFactors f = specular_view_factors(g);
  const double a = (4.0 / 3.0) * pressure_scale(flux_wpm2, a_c_mps2) * (f.g_fns_in - f.g_fns_out);
  return n_dot_r >= 0.0 ? Eigen::Vector3d(a * n_hat) : Eigen::Vector3d(-a * n_hat);
}

}  // namespace sailforce::radiation
