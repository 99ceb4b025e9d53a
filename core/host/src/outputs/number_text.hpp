#pragma once
// Numbers as text for the per-sample output rows: correctly rounded, the same characters as
// printf("%.*f") / fmt's "{:.Nf}" (and "%.*e" / "{:.Ne}"), through std::to_chars (libstdc++'s
// Ryu printf), which costs about half of fmt's formatting per value; a 10-day run writes 14 400
// rows of 15 and 7 numbers.
#include <charconv>
#include <string>

namespace sailforce::host::detail {

/// `value` with `digits` decimals appended to `out` (e.g. 3 → "-12.346").
inline void append_fixed(std::string& out, double value, int digits) {
  char buf[400];  // |v| < 1.8e308: at most 309 integer digits, the point and the decimals
  const auto r = std::to_chars(buf, buf + sizeof buf, value, std::chars_format::fixed, digits);
  out.append(buf, r.ptr);
}

/// `value` in scientific notation with `digits` decimals (e.g. 2 → "1.23e-04").
inline void append_scientific(std::string& out, double value, int digits) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, value, std::chars_format::scientific, digits);
  out.append(buf, r.ptr);
}

}  // namespace sailforce::host::detail
