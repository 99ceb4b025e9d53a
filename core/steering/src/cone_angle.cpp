#include <sailforce/constants.hpp>
#include <sailforce/steering/cone_angle.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace sailforce::steering {

namespace {

constexpr double kHalfPi = 0.5 * kPi;

// J, J', J'' in one pass, from c = cos α, s = sin α (d/dα c = −s, d/dα s = c).
struct Derivs {
  double j;
  double dj;
  double d2j;
};

struct Coeffs {
  double a, b, d;

  double f_of(double c, double s) const { return c * (c * (a * c + b) + d * s * s); }
  double g_of(double c, double s) const { return c * s * ((a - d) * c + b); }
  double value(double c, double s, double ca, double sa) const { return ca * f_of(c, s) + sa * g_of(c, s); }

  Derivs derivs(double c, double s, double ca, double sa) const {
    const double c2 = c * c;
    const double s2 = s * s;
    const double f = c * (c * (a * c + b) + d * s2);
    const double g = c * s * ((a - d) * c + b);
    const double p = -3.0 * a * c2 - 2.0 * b * c - d * s2 + 2.0 * d * c2;
    const double df = s * p;
    const double dg = (a - d) * (c2 * c - 2.0 * c * s2) + b * (c2 - s2);
    const double d2f = c * p + s2 * (6.0 * a * c + 2.0 * b - 6.0 * d * c);
    const double d2g = (a - d) * (2.0 * s2 * s - 7.0 * c2 * s) - 4.0 * b * c * s;
    return {ca * f + sa * g, ca * df + sa * dg, ca * d2f + sa * d2g};
  }
};

// Scan grid over the pitch for the robust search; the ends are exact (c = 0, s = 1 at π/2 makes
// J(π/2) = 0 exactly, which decides feathering).
constexpr int kScanIntervals = 256;
struct ScanGrid {
  std::array<double, kScanIntervals + 1> alpha, c, s;
  ScanGrid() {
    for (int k = 0; k <= kScanIntervals; ++k) {
      alpha[k] = kHalfPi * k / kScanIntervals;
      c[k] = std::cos(alpha[k]);
      s[k] = std::sin(alpha[k]);
    }
    c[0] = 1.0;
    s[0] = 0.0;
    c[kScanIntervals] = 0.0;
    s[kScanIntervals] = 1.0;
  }
};
const ScanGrid& scan_grid() {
  static const ScanGrid grid;
  return grid;
}

CosSin cos_sin_exact(double alpha) {
  if (alpha <= 0.0) return {1.0, 0.0};
  if (alpha >= kHalfPi) return {0.0, 1.0};
  return {std::cos(alpha), std::sin(alpha)};
}

OpticalConeAngleOptimizer::Result feathered_result() { return {kHalfPi, 0.0, true, 0.0, 1.0}; }

OpticalConeAngleOptimizer::Result nan_result() {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  return {nan, nan, false, nan, nan};
}

}  // namespace

CosSin ideal_optimal_cone_cos_sin(double x, double y) {
  // tan α* = [−3x + R]/(4y) = 2y/(3x + R), R = √(9x² + 8y²): the first form cancels for x > 0,
  // the second for x < 0; both are homogeneous, so the scale of (x, y) drops out.
  y = std::max(y, 0.0);
  const double r = std::sqrt(9.0 * x * x + 8.0 * y * y);
  double num, den;
  if (x >= 0.0) {
    num = 2.0 * y;
    den = 3.0 * x + r;
  } else {
    num = r - 3.0 * x;
    den = 4.0 * y;
  }
  const double norm = std::sqrt(num * num + den * den);
  if (!(norm > 0.0)) return {1.0, 0.0};
  return {den / norm, num / norm};
}

double ideal_optimal_cone_angle_rad(double alpha_tilde_rad) {
  if (std::isnan(alpha_tilde_rad)) return alpha_tilde_rad;
  const double at = std::clamp(alpha_tilde_rad, 0.0, kPi);
  if (at == 0.0) return 0.0;
  if (at == kPi) return kHalfPi;
  const CosSin cs = ideal_optimal_cone_cos_sin(std::cos(at), std::sin(at));
  return std::atan2(cs.sin, cs.cos);
}

OpticalConeAngleOptimizer::OpticalConeAngleOptimizer(const radiation::OpticalSail& sail, int table_nodes)
    : sail_(sail) {
  if (table_nodes < 16) {
    throw std::invalid_argument("OpticalConeAngleOptimizer: table_nodes must be >= 16, got " +
                                std::to_string(table_nodes));
  }
  const auto& f = sail.front;
  const double rs = f.reflectivity * f.specular_fraction;
  a_ = 1.0 + rs;
  b_ =
      (1.0 - f.specular_fraction) * f.reflectivity * f.non_lambertian + (1.0 - f.reflectivity) * radiation::kappa(sail);
  d_ = 1.0 - rs;
  const Coeffs k{a_, b_, d_};
  const ScanGrid& grid = scan_grid();
  scan_f_.resize(kScanIntervals);
  scan_g_.resize(kScanIntervals);
  for (int i = 0; i < kScanIntervals; ++i) {
    scan_f_[static_cast<std::size_t>(i)] = k.f_of(grid.c[i], grid.s[i]);
    scan_g_[static_cast<std::size_t>(i)] = k.g_of(grid.c[i], grid.s[i]);
  }

  // Feathering threshold: first α̃ of a coarse grid where the search feathers, then bisection.
  // Beyond the first crossing everything is taken as feathered (J decreases with α̃ for any
  // physical sail as q̂ turns away from the light).
  constexpr int kCoarse = 512;
  double lo = 0.0;
  double hi = kPi;
  bool found = false;
  for (int j = 0; j <= kCoarse; ++j) {
    const double at = kPi * j / kCoarse;
    if (solve(std::cos(at), j == kCoarse ? 0.0 : std::sin(at)).feathered) {
      hi = at;
      lo = j == 0 ? 0.0 : kPi * (j - 1) / kCoarse;
      found = j > 0;
      break;
    }
  }
  if (found) {
    for (int it = 0; it < 80 && hi - lo > 1e-15; ++it) {
      const double mid = 0.5 * (lo + hi);
      if (solve(std::cos(mid), std::sin(mid)).feathered) {
        hi = mid;
      } else {
        lo = mid;
      }
    }
    feather_threshold_rad_ = lo;
  } else {
    // Feathers already at α̃ = 0 (N(0) ≤ 0: not a physical sail), or never before π.
    feather_threshold_rad_ = hi == 0.0 ? 0.0 : kPi;
  }

  if (feather_threshold_rad_ > 0.0) {
    alpha_table_.resize(static_cast<std::size_t>(table_nodes));
    const double step = feather_threshold_rad_ / (table_nodes - 1);
    inv_step_ = 1.0 / step;
    for (int i = 0; i < table_nodes; ++i) {
      const double at = i == table_nodes - 1 ? feather_threshold_rad_ : step * i;
      alpha_table_[static_cast<std::size_t>(i)] = solve(std::cos(at), std::sin(at)).cone_angle_rad;
    }
    // Past 0.8π, t = tan(α̃/2) grows too fast for a uniform grid (t → ∞ at α̃ = π); there
    // optimal_cos_sin() falls back to optimal().
    const double reach = std::min(feather_threshold_rad_, 0.8 * kPi);
    feather_t_ = feather_threshold_rad_ >= kPi ? std::numeric_limits<double>::infinity()
                                               : std::tan(0.5 * feather_threshold_rad_);
    t_max_ = reach == feather_threshold_rad_ ? feather_t_ : std::tan(0.5 * reach);
    cs_table_.resize(static_cast<std::size_t>(table_nodes));
    const double t_step = t_max_ / (table_nodes - 1);
    inv_t_step_ = 1.0 / t_step;
    for (int i = 0; i < table_nodes; ++i) {
      // The node's α̃ from t with the same rational forms the caller's pair maps to. The α̃
      // table + Newton (agreeing with the search to ~1e-15) fills it at a fraction of the cost of
      // a search per node; the threshold node itself, where optimal() feathers, is searched.
      const double t = i == table_nodes - 1 ? t_max_ : t_step * i;
      const double w = 1.0 / (1.0 + t * t);
      const double ca = (1.0 - t * t) * w, sa = 2.0 * t * w;
      Result r = optimal(2.0 * std::atan(t), ca, sa);
      if (r.feathered) r = solve(ca, sa);
      cs_table_[static_cast<std::size_t>(i)] = {r.cos_cone, r.sin_cone};
    }
    build_interior_table(table_nodes);
  }
}

void OpticalConeAngleOptimizer::build_interior_table(int table_nodes) {
  // Only a threshold the attitude jumps at is a switch: from below α̃ = 0.9π (the "ideal" optics
  // feather within ~1e-6 of π, where α* has already reached π/2 continuously).
  if (!(feather_threshold_rad_ > 0.0 && feather_threshold_rad_ < 0.9 * kPi)) return;
  const Result at_threshold = solve(std::cos(feather_threshold_rad_), std::sin(feather_threshold_rad_));
  if (at_threshold.feathered) return;
  const Coeffs k{a_, b_, d_};
  const double reach = std::min(feather_threshold_rad_ + kInteriorReach_rad, 0.95 * kPi);
  const double t_end = std::tan(0.5 * reach);
  const int n = std::max(16, table_nodes / 8);
  const double t_step = (t_end - feather_t_) / (n - 1);
  // Continuation: Newton on dJ/dα = 0 from the previous node's α*, kept while the maximum stays
  // regular (J″ < 0) and inside (0, π/2); the table ends at the last such node (the maximum
  // merges with a minimum there and ceases to exist).
  double alpha = at_threshold.cone_angle_rad;
  std::vector<CosSin> table;
  for (int i = 0; i < n; ++i) {
    const double t = feather_t_ + t_step * i;
    const double w = 1.0 / (1.0 + t * t);
    const double ca = (1.0 - t * t) * w, sa = 2.0 * t * w;
    bool regular = false;
    for (int it = 0; it < 60; ++it) {
      const CosSin cs = cos_sin_exact(alpha);
      const Derivs dv = k.derivs(cs.cos, cs.sin, ca, sa);
      if (!(dv.d2j < 0.0)) break;
      const double step = -dv.dj / dv.d2j;
      alpha += std::clamp(step, -0.05, 0.05);
      if (std::abs(step) < 1e-15) {
        regular = true;
        break;
      }
    }
    if (!regular || !(alpha > 0.0 && alpha < kHalfPi)) break;
    table.push_back(cos_sin_exact(alpha));
  }
  if (table.size() < 4) return;
  interior_table_ = std::move(table);
  interior_t_max_ = feather_t_ + t_step * static_cast<double>(interior_table_.size() - 1);
  inv_interior_t_step_ = 1.0 / t_step;
}

OpticalConeAngleOptimizer::Result OpticalConeAngleOptimizer::finish(double alpha, double c, double s, double ca,
                                                                    double sa) const {
  const double j = Coeffs{a_, b_, d_}.value(c, s, ca, sa);
  if (!(j > 0.0) || alpha >= kHalfPi) return feathered_result();
  return {alpha, j, false, c, s};
}

OpticalConeAngleOptimizer::Result OpticalConeAngleOptimizer::solve(double ca, double sa) const {
  const Coeffs k{a_, b_, d_};
  const ScanGrid& grid = scan_grid();
  // The scan skips α = π/2 (J = 0 exactly there, the feathered attitude): near the feathering
  // threshold the interior maximum is positive but smaller than the scan's curvature error, and
  // must still be refined before comparing with 0.
  int best = 0;
  double best_j = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < kScanIntervals; ++i) {
    const double j = ca * scan_f_[static_cast<std::size_t>(i)] + sa * scan_g_[static_cast<std::size_t>(i)];
    if (j > best_j) {
      best_j = j;
      best = i;
    }
  }
  double alpha = grid.alpha[best];
  // Refine inside the two neighbouring intervals if dJ/dα changes sign there (interior maximum);
  // otherwise the maximum sits on a boundary (α = 0 or π/2) at the scanned node.
  double lo = grid.alpha[std::max(best - 1, 0)];
  double hi = grid.alpha[std::min(best + 1, kScanIntervals)];
  CosSin cl = cos_sin_exact(lo);
  CosSin ch = cos_sin_exact(hi);
  // (≤ 0 at the upper end: for r̃f sf = 1, dJ/dα = 0 at α = π/2 for every α̃.)
  if (k.derivs(cl.cos, cl.sin, ca, sa).dj > 0.0 && k.derivs(ch.cos, ch.sin, ca, sa).dj <= 0.0) {
    double x = alpha;
    for (int it = 0; it < 100; ++it) {
      const CosSin cs = cos_sin_exact(x);
      const Derivs dv = k.derivs(cs.cos, cs.sin, ca, sa);
      if (dv.dj > 0.0) {
        lo = x;
      } else if (dv.dj < 0.0) {
        hi = x;
      } else {
        break;
      }
      double next = dv.d2j < 0.0 ? x - dv.dj / dv.d2j : 0.5 * (lo + hi);
      if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
      const double dx = std::abs(next - x);
      x = next;
      if (dx < 1e-16 || hi - lo < 1e-16) break;
    }
    const CosSin cs = cos_sin_exact(x);
    const double jx = k.value(cs.cos, cs.sin, ca, sa);
    if (jx >= best_j) {
      alpha = x;
      best_j = jx;
    }
  }
  const CosSin cs = cos_sin_exact(alpha);
  return finish(alpha, cs.cos, cs.sin, ca, sa);
}

OpticalConeAngleOptimizer::Result OpticalConeAngleOptimizer::optimal(double alpha_tilde_rad) const {
  if (std::isnan(alpha_tilde_rad)) return nan_result();
  const double at = std::clamp(alpha_tilde_rad, 0.0, kPi);
  if (at >= feather_threshold_rad_) return feathered_result();
  return optimal(at, std::cos(at), std::sin(at));
}

OpticalConeAngleOptimizer::Result OpticalConeAngleOptimizer::optimal(double alpha_tilde_rad, double ca,
                                                                     double sa) const {
  if (std::isnan(alpha_tilde_rad)) return nan_result();
  const double at = std::clamp(alpha_tilde_rad, 0.0, kPi);
  if (at >= feather_threshold_rad_) return feathered_result();

  // 4-point Lagrange cubic on nodes i−1 … i+2 (shifted stencil in the end cells).
  const int n = static_cast<int>(alpha_table_.size());
  const double x = at * inv_step_;
  const int i = std::clamp(static_cast<int>(x), 1, n - 3);
  const double t = x - i;
  const double tp = t + 1.0, tm = t - 1.0, tm2 = t - 2.0;
  const double* y = alpha_table_.data() + (i - 1);
  double alpha =
      (-t * tm * tm2 * y[0] + t * tp * tm * y[3]) * (1.0 / 6.0) + (tp * tm * tm2 * y[1] - tp * t * tm2 * y[2]) * 0.5;
  alpha = std::clamp(alpha, 0.0, kHalfPi);

  double c = std::cos(alpha);
  double s = std::sin(alpha);
  const Derivs dv = Coeffs{a_, b_, d_}.derivs(c, s, ca, sa);
  if (dv.d2j < 0.0) {
    const double delta = -dv.dj / dv.d2j;
    // The table is accurate to ~1e-12 rad, so the step is tiny: rotate (c, s) by a series
    // (exact to rounding for |δ| ≤ 1e-3) instead of a second sincos. Larger steps only occur in
    // cells where the optimum leaves a boundary; there recompute.
    if (std::abs(delta) <= 1e-3) {
      const double d2 = delta * delta;
      const double cd = 1.0 - d2 * (0.5 - d2 * (1.0 / 24.0));
      const double sd = delta * (1.0 - d2 * (1.0 / 6.0 - d2 * (1.0 / 120.0)));
      const double cn = c * cd - s * sd;
      const double sn = s * cd + c * sd;
      c = cn;
      s = sn;
      alpha += delta;
    } else if (std::abs(delta) <= 0.1) {
      alpha += delta;
      c = std::cos(alpha);
      s = std::sin(alpha);
    }
  }
  if (alpha <= 0.0) {
    alpha = 0.0;
    c = 1.0;
    s = 0.0;
  }
  return finish(alpha, c, s, ca, sa);
}

// Inline in both callers: the global optimum's path runs once per right-hand side and must cost
// what it did before the interior table shared this code (a call here was ≈ 15 instructions).
[[gnu::always_inline]] inline CosSin OpticalConeAngleOptimizer::interpolate_refine(const std::vector<CosSin>& table,
                                                                                   double x, double ca,
                                                                                   double sa) const {
  // The same 4-point Lagrange cubic as optimal(), on cos α* and sin α*.
  const int n = static_cast<int>(table.size());
  const int i = std::clamp(static_cast<int>(x), 1, n - 3);
  const double t = x - i;
  const double tp = t + 1.0, tm = t - 1.0, tm2 = t - 2.0;
  const double w0 = -t * tm * tm2 * (1.0 / 6.0), w3 = t * tp * tm * (1.0 / 6.0);
  const double w1 = tp * tm * tm2 * 0.5, w2 = -tp * t * tm2 * 0.5;
  const CosSin* y = table.data() + (i - 1);
  double c = std::max(w0 * y[0].cos + w1 * y[1].cos + w2 * y[2].cos + w3 * y[3].cos, 0.0);
  double s = std::max(w0 * y[0].sin + w1 * y[1].sin + w2 * y[2].sin + w3 * y[3].sin, 0.0);
  // |c² + s² − 1| is of the interpolation error (≲ 1e-12): one Newton step of 1/√ from 1 leaves
  // (3/8)(c² + s² − 1)² ≈ 1e-25.
  const double scale = 1.5 - 0.5 * (c * c + s * s);
  c *= scale;
  s *= scale;

  const Derivs dv = Coeffs{a_, b_, d_}.derivs(c, s, ca, sa);
  if (dv.d2j < 0.0) {
    const double delta = -dv.dj / dv.d2j;
    // As in optimal(): rotate by the series for tiny steps, else by one sincos.
    double cd, sd;
    if (std::abs(delta) <= 1e-3) {
      const double d2 = delta * delta;
      cd = 1.0 - d2 * (0.5 - d2 * (1.0 / 24.0));
      sd = delta * (1.0 - d2 * (1.0 / 6.0 - d2 * (1.0 / 120.0)));
    } else if (std::abs(delta) <= 0.1) {
      cd = std::cos(delta);
      sd = std::sin(delta);
    } else {
      cd = 1.0;
      sd = 0.0;
    }
    const double cn = c * cd - s * sd;
    const double sn = s * cd + c * sd;
    c = cn;
    s = sn;
  }
  if (!(s > 0.0)) {
    c = 1.0;
    s = 0.0;
  }
  return {c, s};
}

OpticalConeAngleOptimizer::ConeCosSin OpticalConeAngleOptimizer::optimal_cos_sin(double ca, double sa) const {
  if (std::isnan(ca) || std::isnan(sa)) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return {nan, nan, nan, false};
  }
  sa = std::max(sa, 0.0);
  // t = tan(α̃/2) = sin α̃/(1 + cos α̃): exact to rounding away from α̃ = π, monotonic in α̃.
  const double den = 1.0 + ca;
  const bool beyond = !(den > 0.0) || sa >= feather_t_ * den;
  if (beyond) return {0.0, 1.0, 0.0, true};
  const double tt = sa / den;
  if (tt > t_max_) {
    const Result r = optimal(std::atan2(sa, ca), ca, sa);
    return {r.cos_cone, r.sin_cone, r.objective, r.feathered};
  }

  const CosSin cs = interpolate_refine(cs_table_, tt * inv_t_step_, ca, sa);
  const double c = cs.cos, s = cs.sin;
  const double j = Coeffs{a_, b_, d_}.value(c, s, ca, sa);
  if (!(j > 0.0) || !(c > 0.0)) return {0.0, 1.0, 0.0, true};
  return {c, s, j, false};
}

OpticalConeAngleOptimizer::ConeCosSin OpticalConeAngleOptimizer::optimal_cos_sin(double ca, double sa,
                                                                                 FeatherSide side) const {
  if (side == FeatherSide::kDecide || !has_feather_switch() || std::isnan(ca) || std::isnan(sa))
    return optimal_cos_sin(ca, sa);
  if (side == FeatherSide::kFeathered) return {0.0, 1.0, 0.0, true};
  sa = std::max(sa, 0.0);
  const double den = 1.0 + ca;
  if (!(den > 0.0)) return {0.0, 1.0, 0.0, true};
  const double tt = sa / den;
  if (tt <= feather_t_) {
    const ConeCosSin r = optimal_cos_sin(ca, sa);
    if (!r.feathered) return r;  // (else J ≤ 0 by rounding at α̃_f: take the continuation)
  }
  // Past the table's end (the fold of the interior maximum, ≈ 3.4° past α̃_f for "acs3"): its
  // last cone angle, held.
  const CosSin cs = tt > interior_t_max_
                        ? interior_table_.back()
                        : interpolate_refine(interior_table_, (tt - feather_t_) * inv_interior_t_step_, ca, sa);
  return {cs.cos, cs.sin, Coeffs{a_, b_, d_}.value(cs.cos, cs.sin, ca, sa), false};
}

OpticalConeAngleOptimizer::Result OpticalConeAngleOptimizer::optimal_by_search(double alpha_tilde_rad) const {
  if (std::isnan(alpha_tilde_rad)) return nan_result();
  const double at = std::clamp(alpha_tilde_rad, 0.0, kPi);
  return solve(std::cos(at), at == kPi ? 0.0 : std::sin(at));
}

double OpticalConeAngleOptimizer::objective(double cone_angle_rad, double alpha_tilde_rad) const {
  const CosSin cs = cos_sin_exact(cone_angle_rad);
  return Coeffs{a_, b_, d_}.value(cs.cos, cs.sin, std::cos(alpha_tilde_rad), std::sin(alpha_tilde_rad));
}

}  // namespace sailforce::steering
