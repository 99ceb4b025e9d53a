#pragma once
/// \file
/// Moon ephemeris: ERFA's eraMoon98 (Meeus, *Astronomical Algorithms* 2nd ed. 1998, ch. 47, with
/// the Simon et al. 1994 mean arguments). Thread-safe, no state.

#include <Eigen/Core>

namespace sailforce::astro {

/// Earth → Moon position [m], geometric, GCRS axes (eraMoon98 note 5: "the same as J2000.0 mean
/// equator and equinox to within 23 mas"; sailforce treats GCRS = GCRF). Input: TT seconds
/// since J2000.0, passed to ERFA as the two-part JD (2451545.0, t/86400), the "J2000 method"
/// that eraMoon98 recommends. Accuracy against ELP/MPP02 over 1950–2100 (eraMoon98 note 3):
/// RMS 6.1 km and 2.9″, worst 31.7 km and 18.3″. ERFA returns au; converted with the IAU 2012
/// au = 1.495978707e11 m (ERFA_DAU). Throws std::invalid_argument for a non-finite tt_s.
Eigen::Vector3d moon_position_gcrf_m(double tt_s);

}  // namespace sailforce::astro
