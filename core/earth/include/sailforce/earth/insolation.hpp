#pragma once
/// \file
/// Top-of-atmosphere insolation, used to turn monthly-mean reflected short-wave maps (W/m²,
/// diurnal means) into albedo coefficients (model.md §7 "map semantics"; data README
/// "Deriving albedo").

namespace sailforce::earth {

/// Low-precision Sun (Astronomical Almanac, ≈ 0.01° in declination 1950–2050).
struct SunDeclination {
  double declination_rad = 0.0;  ///< δ, of date
  double distance_au = 1.0;      ///< Earth–Sun distance [AU]
};

/// \param days_since_j2000 days since 2000-01-01T12:00 (UT and TT are not distinguished).
SunDeclination low_precision_sun(double days_since_j2000);

/// Daily-mean TOA insolation [W/m²] at geocentric latitude lat_rad for a fixed declination and
/// distance: Q = (S0/π)(1 AU/d)² (h0 sin φ sin δ + cos φ cos δ sin h0), cos h0 = −tan φ tan δ
/// clamped to [−1, 1] (h0 = π polar day, 0 polar night).
double daily_mean_insolation_wpm2(double lat_rad, double declination_rad, double distance_au, double s0_wpm2);

/// Mean of the daily-mean insolation [W/m²] over every day of calendar month `month` (1–12) in
/// the years first_year … last_year (the Sun taken at 12:00 UTC each day), and over the
/// latitude band [lat_south_rad, lat_north_rad] weighted by area (4-point Gauss–Legendre in
/// sin lat; pass equal bounds for a point).
double monthly_mean_insolation_wpm2(double lat_south_rad, double lat_north_rad, int month, int first_year,
                                    int last_year, double s0_wpm2);

}  // namespace sailforce::earth
