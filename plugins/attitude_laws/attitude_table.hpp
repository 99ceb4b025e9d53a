#pragma once
/// \file
/// The `table` attitude law's data: a sail attitude profile from a CSV file (e.g. the output of an
/// external trajectory optimiser), read once through the io layer's bounded regular-file reader,
/// validated, and interpolated in time.
///
/// File format (header row required, `#` starts a comment line, blank lines skipped):
///
///     t_s,cone_deg,clock_deg        seconds from the scenario epoch; cone and clock angles
///     epoch_utc,cone_deg,clock_deg  ISO 8601 UTC instants instead of t_s
///     t_s,nx,ny,nz                  the sail normal in GCRF (any length > 0; normalised)
///
/// Cone and clock follow the `fixed-pitch` law: the cone from the sunlight direction ŝ, the clock
/// about ŝ from the projection of the orbit normal ĥ onto the plane ⊥ ŝ.

#include <sailforce/config.hpp>

#include <Eigen/Core>

#include <filesystem>
#include <string>
#include <vector>

namespace sailforce::attitude_laws {

struct AttitudeTable {
  enum class Kind { kConeClock, kNormalGcrf };
  enum class Interpolation { kLinear, kPrevious };
  Kind kind = Kind::kConeClock;
  Interpolation interpolation = Interpolation::kLinear;
  std::vector<double> t_s;              ///< strictly increasing, seconds from the scenario epoch
  std::vector<Eigen::Vector3d> values;  ///< (cone_rad, clock_rad, 0) or a unit normal
  std::filesystem::path file;

  /// The value at t_s (clamped to the ends within 1e-6 s; the caller checks
  /// coverage): cone and clock linear (clock along the shorter arc), the normal
  /// linear then normalised.
  Eigen::Vector3d at(double t_s) const;
};

/// Reads and checks a table file. Throws ConfigError naming FILE:LINE and the
/// column for a missing or unknown header, a row with the wrong number of
/// fields, a value that is not a finite number, an unparsable epoch, times that
/// do not increase strictly, a cone angle outside [0, 90] deg, a zero normal,
/// or fewer than two rows. `epoch_tt_s` converts `epoch_utc` rows (TT seconds
/// since J2000 of the scenario epoch).
AttitudeTable read_attitude_table(const std::filesystem::path& file, double epoch_tt_s);

}  // namespace sailforce::attitude_laws
