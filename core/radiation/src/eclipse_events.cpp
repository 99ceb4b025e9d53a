#include <sailforce/radiation/eclipse_events.hpp>
#include <sailforce/radiation/shadow.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace sailforce::radiation {

std::string_view to_string(EclipseEventKind kind) {
  switch (kind) {
    case EclipseEventKind::kPenumbraEntry:
      return "penumbra_entry";
    case EclipseEventKind::kUmbraEntry:
      return "umbra_entry";
    case EclipseEventKind::kUmbraExit:
      return "umbra_exit";
    case EclipseEventKind::kPenumbraExit:
      return "penumbra_exit";
  }
  return "unknown";
}

Eigen::Vector3d hermite_position_m(double t0, const Eigen::Vector3d& r0, const Eigen::Vector3d& v0, double t1,
                                   const Eigen::Vector3d& r1, const Eigen::Vector3d& v1, double t) {
  const double h = t1 - t0;
  const double s = (t - t0) / h;
  const double s2 = s * s, s3 = s2 * s;
  return (2 * s3 - 3 * s2 + 1) * r0 + (s3 - 2 * s2 + s) * h * v0 + (-2 * s3 + 3 * s2) * r1 + (s3 - s2) * h * v1;
}

double shadow_event_rate_bound_radps(double h_s, const Eigen::Vector3d& r0, const Eigen::Vector3d& v0,
                                     const Eigen::Vector3d& r1, const Eigen::Vector3d& v1, double sun_distance_m) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double re = kEarthRadius_m, rs = kSunRadius_m;
  // p'(t) = (6s² − 6s)(r1 − r0)/h + (3s² − 4s + 1) v0 + (3s² − 2s) v1, s = (t − t0)/h: a quadratic
  // in s, equal to its interpolant through s = 0, ½, 1.
  const Eigen::Vector3d v_mid = 1.5 * (r1 - r0) / h_s - 0.25 * (v0 + v1);
  const double speed = 1.25 * std::max({v0.norm(), v1.norm(), v_mid.norm()});
  // Smallest radius: each half of the pair lies within τ = h/2 of one end k, where |p| ≥
  // r̂_k·p ≥ |r_k| − |ṙ_k| τ − ½ A τ², with ṙ_k = r̂_k·v_k and A the largest |p''| (linear in s,
  // so at an end): a few km below the ends' radii for a near-circular orbit at 60 s.
  const double tau = 0.5 * h_s;
  const Eigen::Vector3d chord = (r1 - r0) / (h_s * h_s);
  const double acc =
      std::max((6.0 * chord - (4.0 * v0 + 2.0 * v1) / h_s).norm(), (6.0 * chord - (2.0 * v0 + 4.0 * v1) / h_s).norm());
  const auto lowest = [&](const Eigen::Vector3d& r, const Eigen::Vector3d& v) {
    const double rn = r.norm();
    return rn - std::abs(r.dot(v)) / rn * tau - 0.5 * acc * tau * tau;
  };
  const double rho = std::min(lowest(r0, v0), lowest(r1, v1));
  const double rho_max = std::max(r0.norm(), r1.norm()) + 0.5 * speed * h_s;
  if (!(rho > re) || !(sun_distance_m - rho_max > rs)) return kInf;
  const double d = sun_distance_m - rho_max;  // sail → Sun, at least
  const double rel_speed = speed + kEarthOrbitalSpeedBound_mps;
  const double c_rate = speed / rho + rel_speed / d;
  // b changes with the radial speed ṙ = r̂·p' only, small on a near-circular orbit: within τ of
  // end k, |ṙ| ≤ |ṙ_k| + (V²/ρ + A) τ, as d(r̂·p')/dt = (|p'|² − ṙ²)/|p| + r̂·p''.
  const double radial_speed =
      std::min(speed, std::max(std::abs(r0.dot(v0)) / r0.norm(), std::abs(r1.dot(v1)) / r1.norm()) +
                          (speed * speed / rho + acc) * tau);
  const double b_rate = re * radial_speed / (rho * std::sqrt((rho - re) * (rho + re)));
  const double a_rate = rs * rel_speed / (d * std::sqrt((d - rs) * (d + rs)));
  return c_rate + b_rate + a_rate;
}

EclipseLocator::EclipseLocator(std::function<Eigen::Vector3d(double)> sun_gcrf_m) : sun_(std::move(sun_gcrf_m)) {}

EclipseLocator::Sample EclipseLocator::make(double t, const Eigen::Vector3d& r, const Eigen::Vector3d& v) const {
  const Eigen::Vector3d sun = sun_(t);
  const ShadowEventValues g = shadow_event_values(r, sun);
  return {t, r, v, g.penumbra, g.umbra, sun.norm()};
}

void EclipseLocator::add_sample(double t_s, const Eigen::Vector3d& r_gcrf_m, const Eigen::Vector3d& v_gcrf_mps) {
  const Sample s = make(t_s, r_gcrf_m, v_gcrf_mps);
  if (!have_) {
    first_ = last_ = s;
    have_ = true;
    return;
  }
  if (!(s.t > last_.t)) return;  // repeated instant (a run's last sample may repeat an output time)
  scan(last_, s);
  last_ = s;
}

// Both functions are checked at sub-intervals of at most 5 s, so an eclipse
// shorter than the sample spacing (a grazing pass) is still bracketed; each
// bracket is bisected to 1e-6 s. Most sample pairs are far from any shadow
// boundary: when both functions at the first sample are farther from zero
// than their largest possible change over the pair (the rate bound above,
// plus 1e-12 rad for the rounding of g), neither has a zero on it, so the
// sub-interval scan would find nothing and is skipped (the found events are
// the same; ≈ 80 % of the pairs of a LEO run at 60 s).
void EclipseLocator::scan(const Sample& a, const Sample& b) {
  const double reach =
      shadow_event_rate_bound_radps(b.t - a.t, a.r, a.v, b.r, b.v, std::min(a.sun_m, b.sun_m)) * (b.t - a.t) + 1e-12;
  if (std::min(std::abs(a.g_pen), std::abs(a.g_umb)) > reach) return;
  const int pieces = std::max(1, static_cast<int>(std::ceil((b.t - a.t) / 5.0)));
  auto at = [&](double t) {
    return make(t, hermite_position_m(a.t, a.r, a.v, b.t, b.r, b.v, t), Eigen::Vector3d::Zero());
  };
  Sample lo = a;
  for (int k = 1; k <= pieces; ++k) {
    const Sample hi = k == pieces ? b : at(a.t + (b.t - a.t) * k / pieces);
    struct Found {
      double t;
      EclipseEventKind kind;
    };
    std::vector<Found> found;
    auto locate = [&](double Sample::*g, EclipseEventKind entry, EclipseEventKind exit) {
      const double g0 = lo.*g, g1 = hi.*g;
      if ((g0 > 0) == (g1 > 0)) return;
      double t0 = lo.t, t1 = hi.t, v0 = g0;
      while (t1 - t0 > 1e-6) {
        const double tm = 0.5 * (t0 + t1);
        const double vm = at(tm).*g;
        if ((vm > 0) == (v0 > 0))
          t0 = tm, v0 = vm;
        else
          t1 = tm;
      }
      found.push_back({0.5 * (t0 + t1), g0 > 0 ? entry : exit});
    };
    locate(&Sample::g_pen, EclipseEventKind::kPenumbraEntry, EclipseEventKind::kPenumbraExit);
    locate(&Sample::g_umb, EclipseEventKind::kUmbraEntry, EclipseEventKind::kUmbraExit);
    std::sort(found.begin(), found.end(), [](const Found& x, const Found& y) { return x.t < y.t; });
    for (const auto& f : found) events_.push_back({f.t, f.kind});
    lo = hi;
  }
}

EclipseTotals EclipseLocator::totals() const {
  EclipseTotals out;
  if (!have_) return out;
  bool in_shadow = first_.g_pen <= 0, in_umbra = first_.g_umb <= 0;
  double shadow_since = first_.t, umbra_since = first_.t;
  for (const auto& e : events_) {
    switch (e.kind) {
      case EclipseEventKind::kPenumbraEntry:
        ++out.penumbra_entries;
        in_shadow = true;
        shadow_since = e.t_s;
        break;
      case EclipseEventKind::kPenumbraExit:
        if (in_shadow) out.time_in_shadow_s += e.t_s - shadow_since;
        in_shadow = false;
        break;
      case EclipseEventKind::kUmbraEntry:
        ++out.umbra_entries;
        in_umbra = true;
        umbra_since = e.t_s;
        break;
      case EclipseEventKind::kUmbraExit:
        if (in_umbra) out.time_in_umbra_s += e.t_s - umbra_since;
        in_umbra = false;
        break;
    }
  }
  if (in_shadow) out.time_in_shadow_s += last_.t - shadow_since;
  if (in_umbra) out.time_in_umbra_s += last_.t - umbra_since;
  return out;
}

}  // namespace sailforce::radiation
