#pragma once
/// \file
/// Time scales (UTC, TAI, TT, TDB) through ERFA. The library's time argument is `tt_s`: TT seconds
/// since J2000.0 (JD 2451545.0 TT = 2000-01-01T12:00:00 TT), a double. At 1e9 s (≈ 32 years) its
/// spacing is 1.2e-7 s, ample for orbit work; conversions keep ERFA's two-part Julian dates
/// internally so no precision is lost before the final subtraction.
///
/// **Validity range: UTC years 1960–2100**, i.e. [1960-01-01T00:00:00, 2101-01-01T00:00:00) UTC.
/// UTC begins in 1960 (ERFA eraDat); for later years the
/// leap-second table is the one compiled into the linked ERFA release, and dates past its last
/// entry assume no further leap seconds (ERFA's "dubious year" warning, raised from five years
/// after the release, is accepted inside 1960–2100 and is an error outside it).
///
/// All functions are pure and thread-safe.

#include <string>
#include <string_view>

namespace sailforce::astro {

/// A TT instant as an ERFA two-part Julian Date, JD(TT) = jd1 + jd2.
/// epoch_from_tt_seconds() puts whole days in jd1 and the fraction of a day in jd2.
struct Epoch {
  double jd1 = 2451545.0;
  double jd2 = 0.0;
};

/// TT seconds since J2000.0 → two-part JD(TT): jd1 = 2451545.0 + whole days, jd2 ∈ [0, 1).
Epoch epoch_from_tt_seconds(double tt_s);

/// Two-part JD(TT) → TT seconds since J2000.0.
double tt_seconds_j2000(const Epoch& epoch);

/// Parses a UTC ISO-8601 time and returns it as a TT epoch. Accepted forms:
/// `YYYY-MM-DD` (00:00:00 UTC), `YYYY-MM-DDThh:mm:ss` and `YYYY-MM-DDThh:mm:ss.fff…` (any number
/// of fraction digits), the last two optionally followed by `Z`. No time-zone offsets, no blanks.
/// `ss` may be 60 on a day that ends in a leap second (e.g. `2016-12-31T23:59:60`).
/// Throws std::invalid_argument naming the text and the fault (syntax, field out of range,
/// impossible date such as 2023-02-30, year outside 1960–2100).
Epoch utc_iso_to_tt_epoch(std::string_view iso_utc);

/// As utc_iso_to_tt_epoch(), in TT seconds since J2000.0.
/// Example: 2023-01-15T00:00:00 UTC → 727012869.184 s (TT − UTC = 69.184 s).
double utc_iso_to_tt_seconds_j2000(std::string_view iso_utc);

/// UTC calendar fields → TT seconds since J2000.0, with the same checks as the ISO parser
/// (second in [0, 60), or [0, 61) on a leap-second day). Throws std::invalid_argument.
double utc_calendar_to_tt_seconds_j2000(int year, int month, int day, int hour, int minute, double second);

/// UTC (quasi-)Julian Date → TT seconds since J2000.0. Precision of a one-part JD: ≈ 40 μs.
/// Throws std::out_of_range outside 1960–2100.
double utc_julian_date_to_tt_seconds_j2000(double jd_utc);

/// TT − UTC [s] at the TT instant: ΔAT (TAI − UTC, leap seconds from ERFA eraDat) + 32.184 s.
/// 69.184 s from 2017-01-01 on. Throws std::out_of_range outside 1960–2100.
double tt_minus_utc_s(double tt_s);

/// TDB − TT [s] at the geocentre (ERFA eraDtdb, observer at the Earth's centre; |·| < 1.7 ms).
/// Valid for any date (the series degrades gracefully far from J2000).
double tdb_minus_tt_s(double tt_s);

/// TT seconds since J2000.0 → UTC ISO-8601 `YYYY-MM-DDThh:mm:ss[.f…]Z` with `decimals` ∈ [0, 9]
/// decimal places (ERFA eraD2dtf: rounded, leap seconds printed as :60).
/// Throws std::invalid_argument for bad `decimals`, std::out_of_range outside 1960–2100.
std::string tt_seconds_to_utc_iso(double tt_s, int decimals = 3);

/// TT seconds since J2000.0 → UTC quasi-Julian Date (ERFA convention: each UTC day is one JD day,
/// whatever its length). One-part double: ≈ 40 μs resolution. Throws std::out_of_range outside
/// 1960–2100.
double tt_seconds_to_julian_date_utc(double tt_s);

}  // namespace sailforce::astro
