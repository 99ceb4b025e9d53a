#pragma once
// Private to sailforce::astro: helpers shared by time.cpp, sun.cpp and earth_rotation.cpp.

namespace sailforce::astro::detail {

/// A UTC quasi-Julian Date in ERFA's two-part form (utc1 + utc2).
struct UtcJd {
  double utc1;
  double utc2;
};

/// TT seconds since J2000.0 → two-part UTC quasi-JD. Throws std::invalid_argument when tt_s is not
/// finite and std::out_of_range when the UTC year is outside 1960–2100 (`caller` names the public
/// function in the message).
UtcJd tt_seconds_to_utc_jd(double tt_s, const char* caller);

/// Throws std::invalid_argument("<caller>: tt_s = … is not finite") when tt_s is NaN or ±inf.
void require_finite_tt(double tt_s, const char* caller);

}  // namespace sailforce::astro::detail
