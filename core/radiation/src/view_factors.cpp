#include <sailforce/radiation/view_factors.hpp>

#include <sailforce/constants.hpp>

#include <cmath>

namespace sailforce::radiation {

namespace {

constexpr double kInvPi = 1.0 / kPi;

// Case a, G_FNS,in (Eq. 22) written as H²[1/(1 + k) + k(1 − 1.5 s²)]: the printed
// 1 − k[1 − H²(1 − 1.5 s²)] loses everything but eps/H² of relative precision as H → 0.
inline double fns_in_case_a(const CapGeometry& g) {
  const double h2 = g.h * g.h;
  return h2 * (1.0 / (1.0 + g.k) + g.k * (1.0 - 1.5 * g.s * g.s));
}

inline double clamp01(double x) { return x < 0.0 ? 0.0 : (x > 1.0 ? 1.0 : x); }

}  // namespace

ViewFactors view_factors(const CapGeometry& g) {
  const double h = g.h, k = g.k, c = g.c, s = g.s;
  const double h2 = h * h;
  ViewFactors f;
  if (c >= h) {
    // Case a: the sail plane does not cut the visible cap.
    f.g_fns_in = fns_in_case_a(g);
    f.g_fnd_in = h2 * c;
    f.g_ft_in = 1.5 * kPi * h2 * k * s * c;
    return f;
  }
  // Case b (model.md §4.5). (H − c)(H + c) keeps Bc accurate next to the boundary, where the
  // out factors are tiny differences; the atan2 forms avoid acos/asin of arguments near 1.
  const double hmc = (h - c) * (h + c);
  const double bc = hmc > 0.0 ? std::sqrt(hmc) : 0.0;
  const double ck = c * k;
  const double acos_a = atan2_first_quadrant(bc, ck);  // acos(A),   A = c k/(H s)
  const double acos_ma = kPi - acos_a;                 // acos(−A)
  const double asin_ks = atan2_first_quadrant(k, bc);  // asin(k/s)
  const double atan_b = atan2_first_quadrant(bc, c);   // atan(B),   B = Bc/c
  const double c2 = c * c;
  const double bc2 = bc * bc;
  const double bc3 = bc2 * bc;

  const double common = atan_b - 1.5 * bc3 * c - 0.5 * bc * c * (3.0 * c2 - 1.0);
  const double q = 0.5 * k * (h2 * (1.0 - 3.0 * c2) + 2.0);
  f.g_fns_in = 1.0 - (q * acos_ma + common) * kInvPi;
  f.g_fns_out = (common - q * acos_a) * kInvPi;

  const double fnd_common = asin_ks + bc * k;
  const double h2c = h2 * c;
  f.g_fnd_in = 0.5 - (fnd_common - h2c * acos_ma) * kInvPi;
  f.g_fnd_out = 0.5 - (fnd_common + h2c * acos_a) * kInvPi;

  // In case b, s > k ≥ 0 and s > 0, so c/s is finite (it is 0 at α⊕ = 90°).
  const double cos_s = c / s;
  const double three_h2ksc = 3.0 * h2 * k * s * c;
  f.g_ft_in = 0.5 * (2.0 * s * bc3 + 4.0 * s * c2 * bc + 2.0 * bc * c2 * c * cos_s - (1.0 + h2) * bc * c * cos_s +
                     three_h2ksc * acos_ma);
  f.g_ft_out = 0.5 * (s * bc3 * (2.0 - cos_s * cos_s) + 3.0 * s * c2 * bc - three_h2ksc * acos_a);

  // Rounding can leave the factors a few ulp outside [0, 1] where they vanish or saturate.
  f.g_fns_in = clamp01(f.g_fns_in);
  f.g_fns_out = clamp01(f.g_fns_out);
  f.g_fnd_in = clamp01(f.g_fnd_in);
  f.g_fnd_out = clamp01(f.g_fnd_out);
  f.g_ft_in = clamp01(f.g_ft_in);
  f.g_ft_out = clamp01(f.g_ft_out);
  return f;
}

SpecularViewFactors specular_view_factors(const CapGeometry& g) {
  const double h = g.h, k = g.k, c = g.c;
  SpecularViewFactors f;
  if (c >= h) {
    f.g_fns_in = fns_in_case_a(g);
    return f;
  }
  const double hmc = (h - c) * (h + c);
  const double bc = hmc > 0.0 ? std::sqrt(hmc) : 0.0;
  const double acos_a = atan2_first_quadrant(bc, c * k);
  const double atan_b = atan2_first_quadrant(bc, c);
  const double c2 = c * c;
  const double common = atan_b - 1.5 * bc * bc * bc * c - 0.5 * bc * c * (3.0 * c2 - 1.0);
  const double q = 0.5 * k * (h * h * (1.0 - 3.0 * c2) + 2.0);
  f.g_fns_in = clamp01(1.0 - (q * (kPi - acos_a) + common) * kInvPi);
  f.g_fns_out = clamp01((common - q * acos_a) * kInvPi);
  return f;
}

}  // namespace sailforce::radiation
