#pragma once
/// \file
/// Two-sided flat-plate response F(l̂) (model.md §3) and the optical SRP (Eqs. 2–6).
///
/// F is the acceleration, in units of (flux)/(c σ), that a beam of unit flux propagating along l̂
/// gives a flat sail of normal n̂. It is the SRP law, the PRP per-element integrand (model.md §4.1)
/// and the core of the gridded-map model (model.md §7), so it is inline and branch-light.

#include <sailforce/radiation/optics.hpp>

#include <Eigen/Core>

#include <cmath>

namespace sailforce::radiation {

/// Flat-plate coefficients of one face, precomputed from its optics and the sail's κ
/// (model.md §3; all dimensionless). With u = l̂·n̂ and the face lit by the beam,
/// F = [(specular_normal − transversal) u|u| + diffuse_normal u + emission |u|] n̂
///     + transversal |u| l̂,
/// which is the §3 form with n̂_ill = sign(u) n̂ and cos θ = |u| expanded.
struct FaceResponse {
  double specular_normal = 2.0;  ///< 1 + r̃ s            ∈ [1, 2]
  double diffuse_normal = 0.0;   ///< (1 − s) r̃ B        ∈ [0, 1]
  double emission = 0.0;         ///< (1 − r̃) κ          ∈ [−1, 1], acts along the body normal n̂
  double transversal = 0.0;      ///< 1 − r̃ s            ∈ [0, 1]
};

/// Both faces: `front` is used when the beam hits the front (l̂·n̂ > 0), `back` otherwise.
struct SailResponse {
  FaceResponse front;
  FaceResponse back;
};

/// Coefficients of one face given the sail's κ (model.md §3). κ must already be guarded
/// (kappa() returns 0 for the ideal set), so r̃ = 1 gives emission = 0 exactly.
inline FaceResponse face_response(const OpticalSide& side, double kappa_value) {
  const double rs = side.reflectivity * side.specular_fraction;
  return {1.0 + rs, (1.0 - side.specular_fraction) * side.reflectivity * side.non_lambertian,
          (1.0 - side.reflectivity) * kappa_value, 1.0 - rs};
}

/// Coefficients of both faces of `sail` (computes κ once, with the εf + εb = 0 guard).
inline SailResponse sail_response(const OpticalSail& sail) {
  const double k = kappa(sail);
  return {face_response(sail.front, k), face_response(sail.back, k)};
}

/// Two-sided flat-plate response F(l̂) of model.md §3, dimensionless (units of flux/(c σ)).
/// - n_hat: unit sail normal (front → back; front outward normal is −n̂), any frame.
/// - l_hat: unit propagation direction of the beam (source → sail), same frame.
/// The lit face follows sign(l̂·n̂): front if l̂·n̂ > 0, else back; its (r̃, s, B) are used, and the
/// thermal emission (1 − r̃) κ cos θ always acts along n̂. Exactly zero when l̂·n̂ = 0 (edge-on).
/// Written without dividing by sin θ (the T t̂ form: transversal part (1 − r̃ s) cos θ (l̂ − cos θ n̂_ill)).
inline Eigen::Vector3d flat_plate_response(const SailResponse& response, const Eigen::Vector3d& n_hat,
                                           const Eigen::Vector3d& l_hat) {
  const double u = l_hat.dot(n_hat);
  const FaceResponse& f = u > 0.0 ? response.front : response.back;
  const double au = std::abs(u);
  const double normal = (f.specular_normal - f.transversal) * u * au + f.diffuse_normal * u + f.emission * au;
  return normal * n_hat + (f.transversal * au) * l_hat;
}

/// Convenience form of flat_plate_response() from the optics (recomputes κ; in loops build the
/// SailResponse once).
inline Eigen::Vector3d flat_plate_response(const OpticalSail& sail, const Eigen::Vector3d& n_hat,
                                           const Eigen::Vector3d& l_hat) {
  return flat_plate_response(sail_response(sail), n_hat, l_hat);
}

/// Optical SRP acceleration [m/s²], model.md §3 (Eqs. 2–5): a = ν (a_c/2) · distance_scale · F(ŝ).
/// - a_c_mps2: characteristic acceleration at 1 AU [m/s²] (Eq. 6), > 0.
/// - n_hat: unit sail normal; s_hat: unit direction of sunlight propagation (Sun → sail). For the
///   convention n̂·ŝ = cos α ≥ 0 this is exactly N(α) n̂ + T(α) t̂ of Eqs. 4–5 (front lit); a sail
///   turned with its back to the Sun is handled by the same two-sided F.
/// - sun_fraction: shadow factor ν ∈ [0, 1] (model.md §8).
/// - distance_scale: (1 AU/d)² when Sun-distance scaling is on, 1 for the paper (model.md §3).
/// Returns the acceleration in the frame of n_hat and s_hat.
inline Eigen::Vector3d srp_acceleration_mps2(const SailResponse& response, double a_c_mps2,
                                             const Eigen::Vector3d& n_hat, const Eigen::Vector3d& s_hat,
                                             double sun_fraction = 1.0, double distance_scale = 1.0) {
  return (0.5 * a_c_mps2 * sun_fraction * distance_scale) * flat_plate_response(response, n_hat, s_hat);
}

/// srp_acceleration_mps2() from the optics (recomputes κ).
inline Eigen::Vector3d srp_acceleration_mps2(const OpticalSail& sail, double a_c_mps2, const Eigen::Vector3d& n_hat,
                                             const Eigen::Vector3d& s_hat, double sun_fraction = 1.0,
                                             double distance_scale = 1.0) {
  return srp_acceleration_mps2(sail_response(sail), a_c_mps2, n_hat, s_hat, sun_fraction, distance_scale);
}

}  // namespace sailforce::radiation
