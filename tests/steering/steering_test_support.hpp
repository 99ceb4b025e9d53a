#pragma once
// Independent reference physics for the steering tests: the optical SRP of model.md §3
// (Eqs. 2–5) and a brute-force maximisation of the force along a target direction, written
// here from the equations rather than taken from the library.

#include <sailforce/radiation/optics.hpp>

#include <Eigen/Core>

#include <cmath>
#include <random>

namespace steering_test {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDeg = kPi / 180.0;

// Front coefficients entering Eqs. 4–5 and κ (§3, with the 0/0 guard of §4.6).
struct FrontOptics {
  double rf, sf, bf, kappa;
};

inline FrontOptics front_optics(const sailforce::radiation::OpticalSail& sail) {
  const auto& f = sail.front;
  const auto& b = sail.back;
  const double eps_sum = f.emissivity + b.emissivity;
  const double kappa =
      eps_sum == 0.0 ? 0.0 : (f.emissivity * f.non_lambertian - b.emissivity * b.non_lambertian) / eps_sum;
  return {f.reflectivity, f.specular_fraction, f.non_lambertian, kappa};
}

// Eq. 4: N(α), α = pitch.
inline double normal_coefficient(const FrontOptics& o, double pitch) {
  const double c = std::cos(pitch);
  return (1.0 + o.rf * o.sf) * c * c + (1.0 - o.sf) * o.rf * o.bf * c + (1.0 - o.rf) * o.kappa * c;
}

// Eq. 5: T(α).
inline double transversal_coefficient(const FrontOptics& o, double pitch) {
  return (1.0 - o.rf * o.sf) * std::cos(pitch) * std::sin(pitch);
}

// Force component along q̂ in units of a_c/2 for a normal in the (ŝ, q̂) plane at cone angle α
// (model.md §9): J = N cos(α̃ − α) − T sin(α̃ − α).
inline double objective(const FrontOptics& o, double pitch, double alpha_tilde) {
  return normal_coefficient(o, pitch) * std::cos(alpha_tilde - pitch) -
         transversal_coefficient(o, pitch) * std::sin(alpha_tilde - pitch);
}

// Eqs. 2–5 as vectors (ν = 1, units of a_c/2), for n̂·ŝ ≥ 0:
// a = N n̂ + T t̂ with T t̂ = (1 − r̃f sf) cos α (ŝ − cos α n̂).
inline Eigen::Vector3d srp_force(const FrontOptics& o, const Eigen::Vector3d& n_hat, const Eigen::Vector3d& s_hat) {
  const double c = std::min(1.0, std::max(0.0, n_hat.dot(s_hat)));
  const double pitch = std::acos(c);
  return normal_coefficient(o, pitch) * n_hat + (1.0 - o.rf * o.sf) * c * (s_hat - c * n_hat);
}

struct BruteForce {
  double alpha;
  double j;
  bool feathered;
};

// Dense scan of J over [0, π/2] followed by golden-section refinement around the best node.
inline BruteForce brute_force_optimum(const FrontOptics& o, double alpha_tilde, int scan = 4000) {
  const double half_pi = 0.5 * kPi;
  int best = 0;
  double best_j = -1e300;
  // The feathered attitude α = π/2 (J = 0) is compared only after refining the best of the
  // other nodes: near the feathering threshold a positive maximum hides between nodes.
  for (int k = 0; k < scan; ++k) {
    const double a = half_pi * k / scan;
    const double j = objective(o, a, alpha_tilde);
    if (j > best_j) {
      best_j = j;
      best = k;
    }
  }
  double lo = half_pi * std::max(best - 1, 0) / scan;
  double hi = half_pi * std::min(best + 1, scan) / scan;
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
  double f1 = objective(o, x1, alpha_tilde), f2 = objective(o, x2, alpha_tilde);
  for (int it = 0; it < 200 && hi - lo > 1e-15; ++it) {
    if (f1 < f2) {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + g * (hi - lo);
      f2 = objective(o, x2, alpha_tilde);
    } else {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - g * (hi - lo);
      f1 = objective(o, x1, alpha_tilde);
    }
  }
  double x = 0.5 * (lo + hi);
  const double jx = objective(o, x, alpha_tilde);
  if (jx > best_j) {
    best_j = jx;
  } else {
    x = half_pi * best / scan;  // the scanned node (possibly α = 0) is at least as good
  }
  if (!(best_j > 0.0)) return {half_pi, 0.0, true};
  return {x, best_j, false};
}

inline Eigen::Vector3d random_unit(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Vector3d v(n(rng), n(rng), n(rng));
  return v.normalized();
}

}  // namespace steering_test
