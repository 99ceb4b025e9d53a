#pragma once
/// \file
/// Spherical planetary radiation pressure on a flat optical sail: paper Eq. 18 (model.md §4.2)
/// and its ideal-sail special case (model.md §5). The Earth is a Lambertian sphere of radius R
/// whose visible cap has uniform exitance S.

#include <sailforce/constants.hpp>
#include <sailforce/radiation/flat_plate.hpp>
#include <sailforce/radiation/optics.hpp>
#include <sailforce/radiation/view_factors.hpp>

#include <Eigen/Core>

#include <cmath>

namespace sailforce::radiation {

/// Eq. 18 evaluated, with its parts for diagnostics. All vectors in the frame of the inputs
/// (GCRF for the plugins), accelerations in m/s².
struct SphericalPrp {
  Eigen::Vector3d acceleration_mps2 = Eigen::Vector3d::Zero();  ///< total = sum of the three parts
  Eigen::Vector3d normal_mps2 = Eigen::Vector3d::Zero();        ///< specular + diffuse, along n̂_out
  Eigen::Vector3d emission_mps2 = Eigen::Vector3d::Zero();      ///< thermal re-emission, along n̂
  Eigen::Vector3d transversal_mps2 = Eigen::Vector3d::Zero();   ///< along d̂ (0 at α⊕ = 0)
  ViewFactors factors;                                          ///< G factors of the in and out faces (model.md §4.3)
  Eigen::Vector3d n_out_hat = Eigen::Vector3d::UnitZ();         ///< ±n̂, the one with n̂_out·r̂ ≥ 0
  Eigen::Vector3d d_hat = Eigen::Vector3d::Zero();              ///< in-plane part of r̂; zero when undefined
  double h_ratio = 0.0;                                         ///< H = R/r
  double cos_view_angle = 1.0;                                  ///< cos φ = √(1 − H²)
  double cos_pca = 1.0;                                         ///< cos α⊕ = |n̂·r̂|
  double sin_pca = 0.0;                                         ///< sin α⊕ = |r̂ × n̂|
  bool front_in = true;  ///< true when the front faces the Earth (n̂·r̂ ≥ 0)

  /// Planetary cone angle α⊕ ∈ [0, π/2] [rad] (computed on demand: the hot path needs only cos/sin).
  double pca_rad() const { return std::atan2(sin_pca, cos_pca); }
  /// Earth's angular radius seen from the sail φ = asin H ∈ (0, π/2) [rad] ("maximum view angle").
  double view_angle_rad() const { return std::atan2(h_ratio, cos_view_angle); }
};

/// Below this |r̂ × n̂| the direction d̂ is treated as undefined and the transversal term skipped
/// (model.md §4.6). The term is proportional to sin α⊕, so the skipped part is < 1e-12 of a_PRP.
inline constexpr double kTransversalSinPcaFloor = 1e-12;

/// Optical spherical PRP, paper Eq. 18 with the corrections of model.md §4.2 and §11, in m/s²:
///   a = S/(cσ){ (2/3)[(1 + r̃_in s_in) G_FNS,in − (1 + r̃_out s_out) G_FNS,out] n̂_out
///             + [(1 − s_in) r̃_in B_in G_FND,in − (1 − s_out) r̃_out B_out G_FND,out] n̂_out
///             + κ[(1 − r̃_in) G_FND,in + (1 − r̃_out) G_FND,out] n̂
///             + (2/(3π))[(1 − r̃_in s_in) G_FT,in + (1 − r̃_out s_out) G_FT,out] d̂ },
/// with S/(cσ) = (a_c/2)(S/S_sun) (model.md §1, S_sun = kSolarFlux1Au_wpm2).
/// - r_gcrf_m: sail position from the Earth's centre [m], |r| > earth_radius_m (else
///   std::domain_error).
/// - n_hat: unit sail normal (front → back), same frame.
/// - response: both faces' coefficients (sail_response()); the in/out mapping is redone on every
///   call from the sign of n̂·r̂ (model.md §2): n̂·r̂ ≥ 0 → n̂_out = n̂, in = front; else n̂_out = −n̂,
///   in = back. Emission stays along n̂ with κ.
/// - flux_wpm2: planetary exitance S [W/m²] (≥ 0), uniform over the visible cap (model.md §6).
/// - a_c_mps2: characteristic acceleration [m/s²] (Eq. 6), carries the sail loading σ.
/// - earth_radius_m: radius R of the radiating sphere [m].
/// Not multiplied by the shadow factor (model.md §4.2). Thread-safe, no allocation.
SphericalPrp spherical_prp(const Eigen::Vector3d& r_gcrf_m, const Eigen::Vector3d& n_hat, const SailResponse& response,
                           double flux_wpm2, double a_c_mps2, double earth_radius_m = kEarthRadius_m);

/// spherical_prp(...).acceleration_mps2 alone, bit for bit, without filling the parts: what a
/// right-hand side needs.
Eigen::Vector3d spherical_prp_mps2(const Eigen::Vector3d& r_gcrf_m, const Eigen::Vector3d& n_hat,
                                   const SailResponse& response, double flux_wpm2, double a_c_mps2,
                                   double earth_radius_m = kEarthRadius_m);

/// spherical_prp() from the optics (computes κ and the face coefficients on each call).
SphericalPrp spherical_prp(const Eigen::Vector3d& r_gcrf_m, const Eigen::Vector3d& n_hat, const OpticalSail& sail,
                           double flux_wpm2, double a_c_mps2, double earth_radius_m = kEarthRadius_m);

/// Ideal-sail spherical PRP (model.md §5, paper Ref. [1]) [m/s²]:
///   a = (4/3) S/(cσ) [G_FNS,in(H, α⊕) − G_FNS,out(H, α⊕)] n̂_out,   S/(cσ) = (a_c/2)(S/S_sun).
/// Same inputs and preconditions as spherical_prp(); own short path, only the two G_FNS factors
/// are computed (specular_view_factors()). Equals spherical_prp() with the "ideal" preset.
Eigen::Vector3d ideal_spherical_prp_mps2(const Eigen::Vector3d& r_gcrf_m, const Eigen::Vector3d& n_hat,
                                         double flux_wpm2, double a_c_mps2, double earth_radius_m = kEarthRadius_m);

}  // namespace sailforce::radiation
