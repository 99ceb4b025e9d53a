#pragma once
/// \file
/// Locally optimal cone angles of a flat solar sail (model.md §9).
///
/// The cone angle α ∈ [0, π/2] is the angle between the sunlight direction ŝ (Sun → sail) and
/// the sail normal n̂ (n̂·ŝ = cos α ≥ 0: the "pitch" of model.md §2–3). α̃ ∈ [0, π] is the angle
/// between ŝ and the target direction q̂ along which the SRP force is to be maximised. The
/// optimal n̂ lies in the (ŝ, q̂) plane; attitude.hpp builds it.

#include <sailforce/radiation/optics.hpp>

#include <vector>

namespace sailforce::steering {

/// A cosine–sine pair of one angle.
struct CosSin {
  double cos;
  double sin;
};

/// Optimal cone angle of an ideal (perfectly specular) sail [rad], maximising
/// J(α) = cos²α cos(α̃ − α) over α ∈ [0, π/2] (model.md §9):
/// tan α* = [−3 cos α̃ + √(9 cos²α̃ + 8 sin²α̃)]/(4 sin α̃) for α̃ ∈ (0, π); α* = 0 at α̃ = 0;
/// α* → π/2 as α̃ → π (returned exactly at α̃ = π, where J = −cos³α ≤ 0 and the sail feathers).
/// Evaluated in a cancellation-free form. The ideal force along q̂ is 2 cos²α* cos(α̃ − α*) in
/// units of a_c/2.
/// \param alpha_tilde_rad  angle between ŝ and q̂ [rad]; clamped to [0, π].
double ideal_optimal_cone_angle_rad(double alpha_tilde_rad);

/// Same optimum from (k cos α̃, k sin α̃) with any common scale k > 0 (sin part ≥ 0), returned as
/// {cos α*, sin α*} without trigonometric calls (used by optimal_normal_ideal()).
/// Returns {1, 0} for the null pair.
CosSin ideal_optimal_cone_cos_sin(double cos_alpha_tilde, double sin_alpha_tilde);

/// Locally optimal cone angle of an optical sail (McInnes' model, Eqs. 4–5; model.md §3, §9).
///
/// Maximises J(α) = N(α) cos(α̃ − α) − T(α) sin(α̃ − α) over α ∈ [0, π/2], the SRP force
/// component along q̂ in units of a_c/2 (ν = 1), with
/// N(α) = (1 + r̃f sf) cos²α + [(1 − sf) r̃f Bf + (1 − r̃f) κ] cos α, T(α) = (1 − r̃f sf) cos α sin α
/// (front coefficients of the sail, κ from radiation::kappa()). If max J ≤ 0 the sail feathers:
/// α = π/2 (n̂ ⊥ ŝ, zero SRP) and J = 0.
///
/// Method: at construction a robust search (scan of 256 pitches in [0, π/2), safeguarded
/// Newton–bisection on dJ/dα = 0 around the best one, then comparison with the feathered
/// J(π/2) = 0) locates the feathering threshold α̃_f (first α̃ where max J ≤ 0, by bisection)
/// and tabulates α*(α̃) on a uniform grid of `table_nodes` nodes over [0, α̃_f], where α* is
/// smooth (at α̃_f the interior maximum is still regular: α* jumps to π/2 there). optimal()
/// interpolates the table with a 4-point Lagrange cubic and takes one guarded Newton step on
/// dJ/dα = 0 with the analytic derivatives (J, J′, J″ are polynomials in cos α, sin α): the
/// result agrees with the full search to ~1e-15 rad with the default 2049 nodes (~1e-11 with
/// 256). Construction takes ~2 ms. Immutable afterwards: const calls are thread-safe.
class OpticalConeAngleOptimizer {
 public:
  struct Result {
    double cone_angle_rad;  ///< α* ∈ [0, π/2] (π/2 when feathered)
    double objective;       ///< J(α*) > 0: SRP force along q̂ in units of a_c/2 (0 if feathered)
    bool feathered;         ///< true when max J ≤ 0: α = π/2, no SRP
    double cos_cone;        ///< cos α* (exactly 0 when feathered)
    double sin_cone;        ///< sin α* (exactly 1 when feathered)
  };

  /// \param table_nodes  number of α̃ nodes of the table; throws std::invalid_argument if < 16.
  explicit OpticalConeAngleOptimizer(const radiation::OpticalSail& sail, int table_nodes = 2049);

  /// Optimal cone angle for the target angle α̃ [rad] (clamped to [0, π]): table + Newton.
  Result optimal(double alpha_tilde_rad) const;

  /// Same, with cos α̃ and sin α̃ already known (consistent with alpha_tilde_rad): saves one
  /// sincos.
  Result optimal(double alpha_tilde_rad, double cos_alpha_tilde, double sin_alpha_tilde) const;

  /// The optimum as {cos α*, sin α*} and J from cos α̃, sin α̃ alone (a unit pair, sin α̃ ≥ 0),
  /// without any trigonometric call: a second table, uniform in t = tan(α̃/2) = sin α̃/(1 + cos α̃)
  /// (a rational function of the pair), holds cos α* and sin α*; the interpolated pair is
  /// renormalised and refined by the same Newton step as optimal(), applied as a rotation.
  /// Agrees with optimal_by_search() to 2e-15 in cos α* and sin α* (4e-16 measured, tested) and is what
  /// optimal_normal_optical() uses. For α̃ beyond the table's reach (α̃ > 0.8π when the sail
  /// feathers later, e.g. "ideal") it falls back to optimal() with one atan2.
  struct ConeCosSin {
    double cos_cone;   ///< cos α* (exactly 0 when feathered)
    double sin_cone;   ///< sin α* (exactly 1 when feathered)
    double objective;  ///< J(α*), 0 when feathered
    bool feathered;
  };
  ConeCosSin optimal_cos_sin(double cos_alpha_tilde, double sin_alpha_tilde) const;

  /// Side of the feathering threshold an attitude law holds (a switch frozen by the host):
  /// decide (the global optimum above), the interior maximum continued past α̃_f, or feathered.
  enum class FeatherSide { kDecide, kInterior, kFeathered };
  /// The optimum on a given side. kInterior below α̃_f is the global optimum; past α̃_f it is the
  /// local maximum that was global below it (J < 0 there), from a second table built by Newton
  /// continuation, until that maximum merges with a minimum (≈ 3.4° past α̃_f for "acs3"; at most
  /// kInteriorReach_rad), and that last cone angle beyond: a continuous attitude for the
  /// integrator's stages just past a switch, before the host has located the event (the step
  /// is then re-taken up to the event, so these values never enter the trajectory).
  /// kFeathered: α = π/2. Without a feathering switch (has_feather_switch() false) every side
  /// is kDecide.
  ConeCosSin optimal_cos_sin(double cos_alpha_tilde, double sin_alpha_tilde, FeatherSide side) const;
  /// True when the optimum jumps at α̃_f (α̃_f < 0.9π), i.e. the threshold is a switch of the
  /// law; false for sails that feather only as α̃ → π (the "ideal" optics), whose α* reaches π/2
  /// continuously.
  bool has_feather_switch() const { return !interior_table_.empty(); }
  /// Continuous switching function of the threshold: tan(α̃_f/2)(1 + cos α̃) − sin α̃, > 0 on the
  /// interior side; its zero is exactly where optimal_cos_sin() starts to feather.
  double feather_switching_function(double cos_alpha_tilde, double sin_alpha_tilde) const {
    return feather_t_ * (1.0 + cos_alpha_tilde) - sin_alpha_tilde;
  }
  /// How far past α̃_f the interior maximum's table may reach [rad].
  static constexpr double kInteriorReach_rad = 0.35;

  /// The same optimum by the construction-time robust search, without the table: ~15× slower
  /// than optimal(); for diagnostics and reference.
  Result optimal_by_search(double alpha_tilde_rad) const;

  /// Objective J(α; α̃) in units of a_c/2 for any α ∈ [0, π/2], α̃ ∈ [0, π] [rad].
  double objective(double cone_angle_rad, double alpha_tilde_rad) const;

  /// α̃_f [rad]: the sail feathers for α̃ ≥ α̃_f (≈ 135.687° for "acs3", ≈ 131.166° for
  /// "acs3-literal", within ~1e-6 of π for "ideal").
  double feather_threshold_rad() const { return feather_threshold_rad_; }

  const radiation::OpticalSail& sail() const { return sail_; }

 private:
  Result solve(double cos_at, double sin_at) const;
  void build_interior_table(int table_nodes);
  // 4-point Lagrange cubic of a {cos α*, sin α*} table at fractional node x, renormalised and
  // refined by one Newton step on dJ/dα = 0.
  CosSin interpolate_refine(const std::vector<CosSin>& table, double x, double cos_at, double sin_at) const;
  Result finish(double alpha, double c, double s, double cos_at, double sin_at) const;

  radiation::OpticalSail sail_;
  // J(α) = cos α̃ f(α) + sin α̃ g(α), with c = cos α, s = sin α and
  // f = a c³ + b c² + d c s² (force along ŝ), g = (a − d) c² s + b c s (force along p̂).
  double a_ = 0.0;  // 1 + r̃f sf
  double b_ = 0.0;  // (1 − sf) r̃f Bf + (1 − r̃f) κ
  double d_ = 0.0;  // 1 − r̃f sf
  // f and g at the robust search's scan nodes (J there is cos α̃ f + sin α̃ g: two products per
  // node instead of the polynomials; the same operations, so the same bits).
  std::vector<double> scan_f_, scan_g_;
  double feather_threshold_rad_ = 0.0;
  double inv_step_ = 0.0;  // (nodes − 1)/α̃_f
  std::vector<double> alpha_table_;
  // optimal_cos_sin(): {cos α*, sin α*} on a uniform grid in t = tan(α̃/2) over [0, t_max].
  double feather_t_ = 0.0;  // tan(α̃_f/2) (∞ for α̃_f = π)
  double t_max_ = 0.0;      // tan(min(α̃_f, 0.8π)/2)
  double inv_t_step_ = 0.0;
  std::vector<CosSin> cs_table_;
  // The interior maximum past α̃_f, uniform in t over [tan(α̃_f/2), interior_t_max_].
  std::vector<CosSin> interior_table_;
  double interior_t_max_ = 0.0;
  double inv_interior_t_step_ = 0.0;
};

}  // namespace sailforce::steering
