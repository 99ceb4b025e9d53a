#pragma once
/// \file
/// A spherical-harmonic gravity field with fully normalised coefficients C̄_nm, S̄_nm (e.g.
/// GGM03S): the coefficient file reader and the acceleration in the body-fixed frame.
///
/// Potential (outside the reference sphere, n ≥ 2 only; n = 0 is the point mass, which the
/// caller adds with its own μ, and n = 1 vanishes in a centre-of-mass frame):
///   U(r, φ, λ) = (GM/r) Σ_{n=2}^{N} (R/r)^n Σ_{m=0}^{min(n,M)} P̄_nm(sin φ) (C̄_nm cos mλ + S̄_nm sin mλ),
/// a = ∇U. φ geocentric latitude, λ longitude in the body-fixed (ITRF) frame.

#include <Eigen/Core>
#include <sailforce/geopotential/legendre.hpp>
#include <string>
#include <vector>

namespace sailforce::geopotential {

/// Hard limit of the shipped field and of the evaluation's stack buffers.
inline constexpr int kMaxFieldDegree = 180;

/// Coefficients as read, up to the degree/order asked for, indexed by tri_index(n, m).
struct FieldCoefficients {
  std::string origin;        ///< file name, for messages
  double radius_m = 0.0;     ///< reference radius R
  double gm_m3ps2 = 0.0;     ///< GM the coefficients are scaled with
  int max_degree = 0;        ///< N read (≤ the file's)
  int max_order = 0;         ///< M read
  std::vector<double> c, s;  ///< C̄_nm, S̄_nm; zero where m > M
};

/// Reads a fully normalised field file (format: share/gravity/README.md), keeping degree ≤
/// `degree` and order ≤ `order`. Accepted: the compact 4-column file shipped in share/gravity
/// (plain or gzip) and the 6-column Basilisk/JPL-style CSV it was made from. Refused, with
/// "file:line: what": not a regular file, over 64 MiB (compressed or not), a corrupt gzip
/// stream, a malformed or non-finite number, a header that is not fully normalised, R or GM not
/// positive, a degree/order out of order or repeated or missing below `degree`, |C̄|, |S̄| > 1,
/// S̄_n0 ≠ 0, C̄_00 ≠ 1, and a file whose maximum degree is below `degree`.
/// Throws std::runtime_error. Requires 0 ≤ order ≤ degree ≤ kMaxFieldDegree.
FieldCoefficients read_field_coefficients(const std::string& path, int degree, int order);

/// The field's acceleration evaluator. Everything that depends on (n, m) only is precomputed at
/// construction; acceleration_body_mps2() is const, allocation-free and thread-safe (its
/// recursion columns live on the stack, ~9 KB).
///
/// Method: the Cunningham (1970) recursion of V_nm = (R/r)^{n+1} P_nm(sin φ) cos mλ and W_nm
/// (… sin mλ) in Cartesian coordinates with the acceleration formulas of Montenbruck & Gill,
/// *Satellite Orbits* (2000) §3.2.4–3.2.5, Eqs. 3.29–3.33, rewritten for fully normalised V̄_nm =
/// N_nm V_nm so that C̄ V̄ = C V: the vertical factors are the a_nm, b_nm of legendre.hpp, the
/// sectoral factor √((2m+1)/(2m)) (√3 for m = 1), and the acceleration factors the ratios
/// N_nm/N_{n+1,m±1}, N_nm/N_{n+1,m} (docs/model.md §12). Normalised values stay O(1) up to any
/// degree, so there is no overflow (unnormalised P_nm overflow doubles near degree 150); no
/// singularity at the poles (Cartesian form).
class SphericalHarmonicField {
 public:
  /// Keeps degree ≤ c.max_degree and order ≤ min(degree, c.max_order).
  explicit SphericalHarmonicField(const FieldCoefficients& c);

  int degree() const { return n_max_; }
  int order() const { return m_max_; }
  double radius_m() const { return radius_m_; }
  double gm_m3ps2() const { return gm_m3ps2_; }

  /// a = ∇U of the n ≥ 2 terms [m/s²] at r [m], both in the body-fixed frame. |r| > 0.
  Eigen::Vector3d acceleration_body_mps2(const Eigen::Vector3d& r_m) const;

  /// U of the n ≥ 2 terms [m²/s²] at r [m] (body-fixed), summed with fully_normalized_legendre
  /// (a different route from the acceleration's: for diagnostics and energy checks).
  double potential_m2ps2(const Eigen::Vector3d& r_m) const;

 private:
  int n_max_ = 0, m_max_ = 0;
  double radius_m_ = 0.0, gm_m3ps2_ = 0.0;
  std::vector<double> c_, s_;  // tri_index(n, m), n ≤ N (for the potential)
  LegendreFactors f_;          // recursion factors to degree N + 1 (the potential uses them directly)
  // The evaluation's data packed order by order, so that its inner loops over n read memory
  // contiguously (the triangular n(n+1)/2 + m layout strides by n).
  struct Term {
    double c, s, g_plus, g_minus, g_z;  // C̄_nm, S̄_nm and the acceleration factors
  };
  struct Recursion {
    double a, b;  // a_nk, b_nk of legendre.hpp
  };
  std::vector<Term> terms_;       // order m: n = max(2, m) … N, from terms_begin_[m]
  std::vector<int> terms_begin_;  // size M + 2
  std::vector<Recursion> rec_;    // column k: n = k + 1 … N + 1, from rec_begin_[k]
  std::vector<int> rec_begin_;    // size M + 3
};

}  // namespace sailforce::geopotential
