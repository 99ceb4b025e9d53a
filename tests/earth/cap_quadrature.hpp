#pragma once
// Brute-force averages over the visible spherical cap, written for the tests independently of
// the library: midpoint rule in the central angle γ ∈ [0, acos H] about the sub-sail point and
// in azimuth ψ ∈ [0, 2π), with the geometric weights computed from vectors:
//   area:        dA ∝ sin γ dγ dψ
//   solid angle: dΩ = cos ϑ dA / l²,  l = r − P, cos ϑ = P̂·l̂   (unit sphere, r = 1/H)
// Returns both weighted means of f(P̂) at once.

#include <Eigen/Geometry>

#include <cmath>

namespace earth_test {

struct CapMeans {
  double area = 0.0;
  double solid_angle = 0.0;
  double solid_angle_sr = 0.0;  // Σ dΩ, for a sanity check against 2π(1 − √(1 − H²))
};

template <class F>
CapMeans cap_means(const Eigen::Vector3d& r_hat, double H, F f, int n_gamma = 1000, int n_psi = 1000) {
  const double pi = 3.14159265358979323846;
  const Eigen::Vector3d z = r_hat.normalized();
  const Eigen::Vector3d e1 = z.unitOrthogonal();
  const Eigen::Vector3d e2 = z.cross(e1);
  const Eigen::Vector3d r = z / H;
  const double gm = std::acos(H);
  const double dg = gm / n_gamma, dp = 2 * pi / n_psi;
  double sa = 0, wa = 0, so = 0, wo = 0;
  for (int i = 0; i < n_gamma; ++i) {
    const double g = (i + 0.5) * dg;
    const double sg = std::sin(g), cg = std::cos(g);
    for (int j = 0; j < n_psi; ++j) {
      const double p = (j + 0.5) * dp;
      const Eigen::Vector3d P = cg * z + sg * (std::cos(p) * e1 + std::sin(p) * e2);
      const double dA = sg * dg * dp;
      const Eigen::Vector3d l = r - P;
      const double L = l.norm();
      const double cos_theta = P.dot(l) / L;
      const double dO = cos_theta > 0 ? cos_theta * dA / (L * L) : 0.0;
      const double v = f(P);
      sa += v * dA;
      wa += dA;
      so += v * dO;
      wo += dO;
    }
  }
  return {sa / wa, so / wo, wo};
}

}  // namespace earth_test
