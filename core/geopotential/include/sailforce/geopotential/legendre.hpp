#pragma once
/// \file
/// Fully normalised associated Legendre functions P̄_nm (4π / geodesy normalisation, no
/// Condon–Shortley phase): P̄_nm = √((2 − δ_m0)(2n + 1)(n − m)!/(n + m)!) P_nm, so that the
/// mean of (P̄_nm(sin φ) cos mλ)² over the sphere is 1. The recursion factors are shared with the
/// gravity field's V/W recursion (field.hpp), which uses the same a_nm, b_nm.

#include <vector>

namespace sailforce::geopotential {

/// Index of (n, m), 0 ≤ m ≤ n, in a lower-triangular array stored degree by degree.
constexpr int tri_index(int n, int m) { return n * (n + 1) / 2 + m; }

/// Factors of the standard forward-column recursion (Holmes & Featherstone 2002, J. Geodesy
/// 76:279, Eqs. 11–12): P̄_nm = a_nm t P̄_{n−1,m} − b_nm P̄_{n−2,m}, n ≥ m + 1, with
///   a_nm = √((2n − 1)(2n + 1) / ((n − m)(n + m))),
///   b_nm = √((2n + 1)(n + m − 1)(n − m − 1) / ((2n − 3)(n + m)(n − m))),
/// and the sectoral seed P̄_mm = √((2m + 1)/(2m)) u P̄_{m−1,m−1} (m ≥ 2), P̄_11 = √3 u, P̄_00 = 1,
/// t = sin φ, u = cos φ. Indexed by tri_index; a(m, m) and b(m, m) unused (0).
struct LegendreFactors {
  int max_degree = 0;
  std::vector<double> a, b;
  /// Sectoral factors s[m] (s[0] = 0, s[1] = √3).
  std::vector<double> sectoral;
  explicit LegendreFactors(int max_degree);
};

/// P̄_nm(t) for 0 ≤ m ≤ n ≤ f.max_degree, t = sin φ ∈ [−1, 1], into out[tri_index(n, m)].
/// Plain double precision: fine up to degree ~1500 away from the poles; near |t| = 1 the
/// sectoral terms u^m underflow gracefully to 0 (their contribution is then below 1e-300).
void fully_normalized_legendre(const LegendreFactors& f, double t, std::vector<double>& out);

}  // namespace sailforce::geopotential
