#include <sailforce/astro/mean_elements.hpp>

#include <sailforce/constants.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace sailforce::astro {

namespace {

/// The averaged quantities at one instant: a, i, unwrapped Ω, and the
/// eccentricity vector in the node frame (so its angle ω needs no unwrapping
/// and e ≈ 0 is harmless).
struct Averaged {
  double a, i, raan, ex, ey;
};

Averaged lerp(const Averaged& p, const Averaged& q, double f) {
  return {p.a + f * (q.a - p.a), p.i + f * (q.i - p.i), p.raan + f * (q.raan - p.raan), p.ex + f * (q.ex - p.ex),
          p.ey + f * (q.ey - p.ey)};
}

}  // namespace

double orbital_period_s(double semi_major_axis_m, double mu_m3ps2) {
  return 2.0 * kPi * std::sqrt(semi_major_axis_m * semi_major_axis_m * semi_major_axis_m / mu_m3ps2);
}

std::optional<MeanElements> mean_elements_over(std::span<const double> t_s, std::span<const CartesianState> states,
                                               double t_start_s, double t_end_s, double mu_m3ps2) {
  if (t_s.size() != states.size() || t_s.size() < 2 || !(t_end_s > t_start_s)) return std::nullopt;
  if (t_start_s < t_s.front() || t_end_s > t_s.back()) return std::nullopt;
  // Samples [lo, hi] bracket the window: t[lo] ≤ t_start < t[lo+1], t[hi-1] <
  // t_end ≤ t[hi].
  const auto lo = static_cast<std::size_t>(std::upper_bound(t_s.begin(), t_s.end(), t_start_s) - t_s.begin()) - 1;
  const auto hi = static_cast<std::size_t>(std::lower_bound(t_s.begin(), t_s.end(), t_end_s) - t_s.begin());
  if (hi - lo + 1 < 8) return std::nullopt;

  std::vector<Averaged> v;
  v.reserve(hi - lo + 1);
  double turns = 0.0;
  for (std::size_t k = lo; k <= hi; ++k) {
    KeplerElements el;
    try {
      el = cartesian_to_elements(states[k], mu_m3ps2);
    } catch (const std::invalid_argument&) {
      return std::nullopt;
    }
    if (!(el.semi_major_axis_m > 0.0) || !(el.eccentricity < 1.0)) return std::nullopt;
    double raan = el.raan_rad + turns;
    if (!v.empty()) {  // unwrap: the node moves far less than π between samples
      while (raan - v.back().raan > kPi) raan -= 2 * kPi, turns -= 2 * kPi;
      while (raan - v.back().raan < -kPi) raan += 2 * kPi, turns += 2 * kPi;
    }
    v.push_back({el.semi_major_axis_m, el.inclination_rad, raan, el.eccentricity * std::cos(el.arg_perigee_rad),
                 el.eccentricity * std::sin(el.arg_perigee_rad)});
  }
  // Clip the first and last interval to the window.
  std::vector<double> t(t_s.begin() + static_cast<std::ptrdiff_t>(lo),
                        t_s.begin() + static_cast<std::ptrdiff_t>(hi) + 1);
  v.front() = lerp(v[0], v[1], (t_start_s - t[0]) / (t[1] - t[0]));
  t.front() = t_start_s;
  const std::size_t n = t.size();
  v.back() = lerp(v[n - 2], v[n - 1], (t_end_s - t[n - 2]) / (t[n - 1] - t[n - 2]));
  t.back() = t_end_s;

  Averaged sum{0, 0, 0, 0, 0};
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const double w = 0.5 * (t[k + 1] - t[k]);
    sum.a += w * (v[k].a + v[k + 1].a);
    sum.i += w * (v[k].i + v[k + 1].i);
    sum.raan += w * (v[k].raan + v[k + 1].raan);
    sum.ex += w * (v[k].ex + v[k + 1].ex);
    sum.ey += w * (v[k].ey + v[k + 1].ey);
  }
  const double span = t_end_s - t_start_s;
  MeanElements m;
  m.semi_major_axis_m = sum.a / span;
  m.inclination_rad = sum.i / span;
  m.raan_rad = wrap_two_pi(sum.raan / span);
  m.eccentricity = std::hypot(sum.ex, sum.ey) / span;
  m.arg_perigee_rad = m.eccentricity > 0.0 ? wrap_two_pi(std::atan2(sum.ey, sum.ex)) : 0.0;
  m.t_start_s = t_start_s;
  m.t_end_s = t_end_s;
  return m;
}

std::optional<MeanElements> mean_elements_one_period(std::span<const double> t_s,
                                                     std::span<const CartesianState> states, bool at_end,
                                                     double mu_m3ps2) {
  if (t_s.empty() || t_s.size() != states.size()) return std::nullopt;
  const CartesianState& first = at_end ? states.back() : states.front();
  KeplerElements el;
  try {
    el = cartesian_to_elements(first, mu_m3ps2);
  } catch (const std::invalid_argument&) {
    return std::nullopt;
  }
  if (!(el.semi_major_axis_m > 0.0) || !(el.eccentricity < 1.0)) return std::nullopt;
  auto window = [&](double period) {
    return at_end ? mean_elements_over(t_s, states, t_s.back() - period, t_s.back(), mu_m3ps2)
                  : mean_elements_over(t_s, states, t_s.front(), t_s.front() + period, mu_m3ps2);
  };
  const auto guess = window(orbital_period_s(el.semi_major_axis_m, mu_m3ps2));
  if (!guess) return std::nullopt;
  return window(orbital_period_s(guess->semi_major_axis_m, mu_m3ps2));
}

}  // namespace sailforce::astro
