#pragma once
/// \file
/// TT − UTC tabulated by leap-second interval for one span of time, so that code evaluated
/// millions of times per run (Earth rotation in the right-hand side) needs no calendar
/// conversion: inside a tabulated interval TT − UTC is one constant, and UTC = TT − constant is
/// exactly ERFA's UTC (up to the rounding of one subtraction).

#include <vector>

namespace sailforce::astro {

/// TT − UTC [s] over [t_begin_tt_s, t_end_tt_s], by interval of constant ΔAT.
///
/// The table covers whole UTC days from 1972 on (before, ΔAT drifts continuously). A UTC day
/// that ends in a leap second is left out: ERFA spreads the extra second over that day (its
/// quasi-Julian Dates stretch), so no constant reproduces it; callers fall back to the exact
/// conversion there. Immutable after construction: const calls are thread-safe.
class TtUtcOffsets {
 public:
  TtUtcOffsets() = default;
  /// Throws like tt_minus_utc_s() when an end of the span is outside UTC years 1960–2100.
  TtUtcOffsets(double t_begin_tt_s, double t_end_tt_s);

  /// TT − UTC [s] at tt_s if tt_s lies in a tabulated interval, else a negative value (no
  /// tabulated offset is negative: TT − UTC ≥ 42.184 s from 1972 on).
  double offset_s_or_negative(double tt_s) const {
    for (const Interval& iv : intervals_)
      if (tt_s >= iv.tt_begin_s && tt_s < iv.tt_end_s) return iv.tt_minus_utc_s;
    return -1.0;
  }

  /// Number of tabulated intervals (one for a span without leap seconds).
  int interval_count() const { return static_cast<int>(intervals_.size()); }

 private:
  struct Interval {
    double tt_begin_s, tt_end_s, tt_minus_utc_s;
  };
  std::vector<Interval> intervals_;
};

}  // namespace sailforce::astro
