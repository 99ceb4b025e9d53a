#pragma once
/// \file
/// Geometric view factors of a flat plate seen by a Lambertian sphere (paper Eqs. 19–30,
/// model.md §4.3–4.6), in the singularity-free form of model.md §4.5.

#include <sailforce/radiation/atan2_first_quadrant.hpp>

#include <cmath>

namespace sailforce::radiation {

/// The six geometric factors of Eq. 18 (model.md §4.3), dimensionless, each in [0, 1].
/// "in" is the sail face that faces the Earth, "out" the other face (model.md §2).
struct ViewFactors {
  double g_fns_in = 0.0;   ///< G_FNS,in  = (3/(2π)) ∫_{A*in}  cos²θ dΩ        (Eqs. 19, 22, 23)
  double g_fns_out = 0.0;  ///< G_FNS,out = (3/(2π)) ∫_{A*out} cos²θ dΩ        (Eqs. 19, 24)
  double g_fnd_in = 0.0;   ///< G_FND,in  = (1/π) ∫_{A*in}  cos θ dΩ           (Eqs. 20, 25, 26)
  double g_fnd_out = 0.0;  ///< G_FND,out = (1/π) ∫_{A*out} cos θ dΩ           (Eqs. 20, 27)
  double g_ft_in = 0.0;    ///< G_FT,in   = (3/2) ∫_{A*in}  cos θ (l̂·d̂) dΩ     (Eqs. 21, 28, 29)
  double g_ft_out = 0.0;   ///< G_FT,out  = (3/2) ∫_{A*out} cos θ (l̂·d̂) dΩ     (Eqs. 21, 30)
};

/// The two specular factors only (all the ideal-sail model needs, model.md §5).
struct SpecularViewFactors {
  double g_fns_in = 0.0;   ///< G_FNS,in
  double g_fns_out = 0.0;  ///< G_FNS,out
};

/// Sail–Earth geometry in the form the closed forms use (model.md §4.4 shorthand), all
/// dimensionless: h = H = R/r ∈ (0, 1), k = cos φ = √(1 − H²), c = cos α⊕ ∈ [0, 1],
/// s = sin α⊕ ∈ [0, 1]. Build it with cap_geometry(), or fill k and s directly when they are
/// known more accurately (e.g. s = |r̂ × n̂| near α⊕ = 0, k = √((r − R)(r + R))/r near the surface).
struct CapGeometry {
  double h = 0.0;
  double k = 1.0;
  double c = 1.0;
  double s = 0.0;
};

/// CapGeometry from H = R/r and cos α⊕, with the clamps of model.md §4.6: H to [0, 1], c = |cos α⊕|
/// to [0, 1], k = √((1 − H)(1 + H)), s = √((1 − c)(1 + c)) (the factored radicands keep k and s
/// accurate near H = 1 and c = 1).
inline CapGeometry cap_geometry(double h_ratio, double cos_pca) {
  double h = h_ratio < 0.0 ? 0.0 : (h_ratio > 1.0 ? 1.0 : h_ratio);
  double c = cos_pca < 0.0 ? -cos_pca : cos_pca;
  c = c > 1.0 ? 1.0 : c;
  CapGeometry g;
  g.h = h;
  g.c = c;
  const double k2 = (1.0 - h) * (1.0 + h);
  const double s2 = (1.0 - c) * (1.0 + c);
  g.k = k2 > 0.0 ? std::sqrt(k2) : 0.0;
  g.s = s2 > 0.0 ? std::sqrt(s2) : 0.0;
  return g;
}

/// All six view factors (model.md §4.5 form of Eqs. 22–30).
/// - Case a, c ≥ H (α⊕ + φ ≤ π/2): only the in face sees the Earth, out factors are 0 (Eqs. 22,
///   25, 28).
/// - Case b, c < H: both faces see part of the cap (Eqs. 23, 24, 26, 27, 29, 30), with B c =
///   √(H² − c²) and the angles written as well-conditioned atan2 forms:
///   acos(A) = atan2(Bc, c k), asin(k/s) = atan2(k, Bc), atan(B) = atan2(Bc, c), each evaluated
///   by atan2_first_quadrant()
///   (exact rewrites: 1 − A² = (Bc/(H s))² and s² − k² = Bc²), so no digits are lost next to the
///   case boundary c = H, and nothing divides by zero at α⊕ = 90°.
/// Valid for H ∈ [0, 1], α⊕ ∈ [0, π/2]. Thread-safe, no allocation.
ViewFactors view_factors(const CapGeometry& geometry);

/// view_factors() from H = R/r (dimensionless, (0, 1)) and cos α⊕ = |n̂·r̂| (clamped to [0, 1]).
inline ViewFactors view_factors(double h_ratio, double cos_pca) { return view_factors(cap_geometry(h_ratio, cos_pca)); }

/// G_FNS,in and G_FNS,out only (Eqs. 22–24 in the §4.5 form), cheaper than view_factors():
/// case a needs no transcendental call, case b two atan2_first_quadrant(). Same ranges as view_factors().
SpecularViewFactors specular_view_factors(const CapGeometry& geometry);

/// specular_view_factors() from H = R/r and cos α⊕.
inline SpecularViewFactors specular_view_factors(double h_ratio, double cos_pca) {
  return specular_view_factors(cap_geometry(h_ratio, cos_pca));
}

}  // namespace sailforce::radiation
