#pragma once
/// \file
/// The UTC text of many epochs of one run (every output row's epoch) without ERFA's calendar
/// conversion per epoch: the characters of tt_seconds_to_utc_iso(tt_s, 3), ≈ 5 000 instructions
/// there, from TT − UTC tabulated by leap-second interval and integer calendar arithmetic.

#include <sailforce/astro/utc_offsets.hpp>

#include <string>

namespace sailforce::astro {

/// ISO-8601 UTC with milliseconds ("2023-01-15T00:01:00.000Z") of TT seconds since J2000.
/// Inside a tabulated interval (whole UTC days from 1972 on without a leap second, TtUtcOffsets)
/// UTC = TT − one constant: the seconds of the UTC day follow from one subtraction of two numbers
/// below 1.3e5 s (error ≤ 3e-11 s), and their milliseconds are rounded as eraD2dtf rounds them
/// (to nearest, halves away from zero) unless they lie within 1e-9 s of a half millisecond, where
/// the exact conversion decides. Leap-second days, epochs outside the table and the tie cases go
/// to tt_seconds_to_utc_iso(tt_s, 3), so the text is always that function's (tested against it).
/// Not thread-safe (it extends its table as the epochs advance): one per thread.
class UtcMillisecondText {
 public:
  /// The text; throws as tt_seconds_to_utc_iso() outside UTC 1960–2100.
  std::string at(double tt_s);

 private:
  TtUtcOffsets offsets_;
  double span_begin_s_ = 0.0, span_end_s_ = 0.0;  ///< the span offsets_ was built for (TT s)
};

}  // namespace sailforce::astro
