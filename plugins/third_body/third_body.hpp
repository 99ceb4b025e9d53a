#pragma once
/// \file
/// Settings of the `third-body` force model: which point masses perturb the orbit.

#include <sailforce/config.hpp>

namespace sailforce::third_body {

struct ThirdBodySettings {
  bool sun = true;   ///< the Sun, at EvalContext::r_sun_gcrf_m (the host's [environment] sun_ephemeris)
  bool moon = true;  ///< the Moon, from ERFA eraMoon98 (astro/moon.hpp)
};

/// Key `bodies`: an array of distinct names from {"sun", "moon"}, default both; at least one.
ThirdBodySettings parse_third_body_settings(const ConfigView& cfg);

}  // namespace sailforce::third_body
