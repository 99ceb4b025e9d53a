#pragma once
/// \file
/// Mean elements: the time average of the osculating elements over one orbital
/// period, by quadrature of states sampled along a trajectory. Short-period
/// terms (J2's period-T/2 swing of a by ±(3/2) J2 R²/a sin² i ≈ ±9 km at 715
/// km) average out; secular and long-period motion remain. This is the averaged
/// ("mean") orbit an analyst compares between the start and the end of a run,
/// not Brouwer's or Kozai's analytical mean elements: those remove the J2
/// short-period terms by theory, this removes whatever is periodic over one
/// orbit, forces included.

#include <sailforce/astro/elements.hpp>

#include <optional>
#include <span>

namespace sailforce::astro {

/// Averages over the window [t_start_s, t_end_s].
struct MeanElements {
  double semi_major_axis_m = 0.0;
  double eccentricity = 0.0;     ///< |⟨e vector⟩|: the mean of (e cos ω, e sin ω) in the node frame
  double inclination_rad = 0.0;  ///< ⟨i⟩
  double raan_rad = 0.0;         ///< ⟨Ω⟩ (unwrapped over the window), wrapped to [0, 2π)
  double arg_perigee_rad = 0.0;  ///< atan2 of the mean eccentricity vector, [0, 2π)
  double t_start_s = 0.0, t_end_s = 0.0;
};

/// Keplerian period 2π √(a³/μ) [s]; a > 0.
double orbital_period_s(double semi_major_axis_m, double mu_m3ps2);

/// Time average of the osculating elements of `states` (at increasing times
/// `t_s`) over [t_start_s, t_end_s], by the trapezoidal rule on the samples
/// inside the window, with the window's ends interpolated linearly between the
/// neighbouring samples. Angles are unwrapped before averaging (Ω) or averaged
/// as a vector (e, ω), so a node that crosses 0 or an orbit with e ≈ 0 averages
/// correctly. Returns nullopt if the window is not inside the samples, has
/// fewer than 8 samples in it, or any state is not an ellipse.
///
/// Accuracy: for a smooth trajectory sampled at h ≤ T/60 the trapezoidal error
/// is below (2π · 2h/T)²/12 ≈ 1e-3 of the short-period amplitude (≈ 10 m in a
/// for J2 at 715 km).
std::optional<MeanElements> mean_elements_over(std::span<const double> t_s, std::span<const CartesianState> states,
                                               double t_start_s, double t_end_s, double mu_m3ps2);

/// Mean elements over the first orbital period after t_s.front() (at_end =
/// false) or the last one before t_s.back() (at_end = true). The window's
/// length is the Keplerian period of the mean a, found by one fixed-point
/// iteration from the osculating a at the window's first sample (the draconitic
/// period differs from it by O(J2) ≈ 1e-3 relative, a residual of a few metres
/// in a).
std::optional<MeanElements> mean_elements_one_period(std::span<const double> t_s,
                                                     std::span<const CartesianState> states, bool at_end,
                                                     double mu_m3ps2);

}  // namespace sailforce::astro
