#pragma once
/// \file
/// Eclipse entries and exits along a sampled trajectory: the zeros of the
/// penumbra and umbra event functions (shadow.hpp), located by bracketing and
/// bisection on the cubic Hermite interpolant of consecutive samples (position
/// and velocity at both ends). For LEO samples 60 s apart the interpolant's
/// position error is ≈ h⁴ ω⁴ r / 384 ≈ 0.3 m, i.e. ≈ 1e-4 s along the orbit:
/// far below the ≈ 8 s a penumbra lasts. The propagator is not involved, so
/// every run can report its eclipses whatever its shadow model.

#include <Eigen/Core>

#include <functional>
#include <string_view>
#include <vector>

namespace sailforce::radiation {

enum class EclipseEventKind { kPenumbraEntry, kUmbraEntry, kUmbraExit, kPenumbraExit };

/// `penumbra_entry`, `umbra_entry`, `umbra_exit`, `penumbra_exit`.
std::string_view to_string(EclipseEventKind kind);

struct EclipseEvent {
  double t_s;  ///< seconds from the run's start
  EclipseEventKind kind;
};

/// Totals over [first sample, last sample].
struct EclipseTotals {
  int penumbra_entries = 0;  ///< entries into the shadow (the penumbra cone)
  int umbra_entries = 0;
  double time_in_shadow_s = 0.0;  ///< inside the penumbra cone (umbra included)
  double time_in_umbra_s = 0.0;
};

/// Feed it the samples of a run in time order; it finds the events between each
/// pair.
class EclipseLocator {
 public:
  /// sun_gcrf_m(t_s): Earth → Sun vector [m] at t_s seconds from the start.
  explicit EclipseLocator(std::function<Eigen::Vector3d(double)> sun_gcrf_m);

  void add_sample(double t_s, const Eigen::Vector3d& r_gcrf_m, const Eigen::Vector3d& v_gcrf_mps);

  const std::vector<EclipseEvent>& events() const { return events_; }
  EclipseTotals totals() const;

 private:
  struct Sample {
    double t;
    Eigen::Vector3d r, v;
    double g_pen, g_umb;
    double sun_m;  // |Earth → Sun|
  };
  Sample make(double t, const Eigen::Vector3d& r, const Eigen::Vector3d& v) const;
  void scan(const Sample& a, const Sample& b);

  std::function<Eigen::Vector3d(double)> sun_;
  std::vector<EclipseEvent> events_;
  bool have_ = false;
  Sample first_{}, last_{};
};

/// An upper bound [rad/s] of |dg/dt| for both event functions of shadow.hpp (penumbra and umbra)
/// along the cubic Hermite interpolant of two samples h_s apart, with the Sun at least
/// sun_distance_m from the Earth and moving at most kEarthOrbitalSpeedBound_mps. g = c − (b ± a):
/// |dc/dt| ≤ |d(−r̂)/dt| + |d(ŝ_dir)/dt| ≤ V/ρ + (V + V_sun)/(D − ρ'), |db/dt| ≤ R |ṙ|/(ρ √(ρ² − R²))
/// (b = asin(R/|r|); |ṙ| from the ends' radial speeds and its largest rate of change), |da/dt| ≤ R_sun (V + V_sun)/(d
/// √(d² − R_sun²)), with V the interpolant's largest speed (its derivative is quadratic in time: 1.25 × the largest of
/// the speeds at the ends and the midpoint, the Lebesgue constant of those three nodes), ρ a lower bound of its radius
/// (from the radial speed and the largest |p''| at the ends) and ρ' ≥ max(|r0|, |r1|) + V h/2 an upper one. Infinity
/// when ρ ≤ R (no bound: scan).
double shadow_event_rate_bound_radps(double h_s, const Eigen::Vector3d& r0, const Eigen::Vector3d& v0,
                                     const Eigen::Vector3d& r1, const Eigen::Vector3d& v1, double sun_distance_m);

/// The Earth's orbital speed is 29.3–30.3 km/s: a bound for the Sun's motion seen from the Earth.
inline constexpr double kEarthOrbitalSpeedBound_mps = 3.1e4;

/// Cubic Hermite position at t ∈ [t0, t1] from (r, v) at both ends.
Eigen::Vector3d hermite_position_m(double t0, const Eigen::Vector3d& r0, const Eigen::Vector3d& v0, double t1,
                                   const Eigen::Vector3d& r1, const Eigen::Vector3d& v1, double t);

}  // namespace sailforce::radiation
