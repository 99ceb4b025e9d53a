#pragma once
// Numbers as text for the per-sample output rows: correctly rounded, the same characters as
// printf("%.*f") / fmt's "{:.Nf}" (and "%.*e" / "{:.Ne}"); a 10-day run writes 14 400 rows of 15
// and 7 numbers. std::to_chars (libstdc++'s Ryu printf) is exact for every double but costs
// ≈ 1 000 instructions per value; the rows' values (km, km/s, degrees, seconds) have at most
// ≈ 13 significant digits at their decimals, which one multiplication and an integer print
// give exactly except next to a rounding tie (append_fixed).
#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>

namespace sailforce::host::detail {

/// `value` with `digits` decimals appended to `out` through std::to_chars: exact for any double.
inline void append_fixed_exact(std::string& out, double value, int digits) {
  char buf[400];  // |v| < 1.8e308: at most 309 integer digits, the point and the decimals
  const auto r = std::to_chars(buf, buf + sizeof buf, value, std::chars_format::fixed, digits);
  out.append(buf, r.ptr);
}

/// "00" … "99": the two characters of each number below 100.
struct DigitPairs {
  char text[200];
  constexpr DigitPairs() : text() {
    for (int i = 0; i < 100; ++i) {
      text[2 * i] = static_cast<char>('0' + i / 10);
      text[2 * i + 1] = static_cast<char>('0' + i % 10);
    }
  }
};
inline constexpr DigitPairs kDigitPairs{};

/// `value` with `digits` decimals appended to `out` (e.g. 3 → "-12.346"), the characters of
/// append_fixed_exact. Fast path: y = |v|·10^d (10^d exact for d ≤ 15) is |v|·10^d within half
/// an ulp of y, i.e. within y·2⁻⁵³; unless y lies within y·2⁻⁵⁰ of a half-integer (a rounding tie
/// of the exact value could then go either way), the integer nearest y is the exact value's
/// correctly rounded digits. Ties, y ≥ 2⁵⁰ (where an ulp of y reaches 1/4), NaN and infinities go
/// to std::to_chars.
inline void append_fixed(std::string& out, double value, int digits) {
  static constexpr double kPow10[] = {1e0, 1e1, 1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                      1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15};
  if (digits < 0 || digits > 15) return append_fixed_exact(out, value, digits);
  const double y = std::fabs(value) * kPow10[digits];
  if (!(y < 0x1p50)) return append_fixed_exact(out, value, digits);
  const double whole = std::floor(y);
  const double frac = y - whole;  // exact: y and ⌊y⌋ are multiples of ulp(y) below 2⁵⁰
  if (std::fabs(frac - 0.5) <= y * 0x1p-50) return append_fixed_exact(out, value, digits);
  std::uint64_t n = static_cast<std::uint64_t>(whole) + (frac > 0.5 ? 1u : 0u);
  // Digits from the right, two per division (half the divisions of one at a time): `digits`
  // decimals, the point, then at least one integer digit.
  char buf[40];
  char* p = buf + sizeof buf;
  const auto pair = [&p](std::uint64_t two) {
    p -= 2;
    std::memcpy(p, kDigitPairs.text + 2 * two, 2);
  };
  int k = digits;
  for (; k >= 2; k -= 2) {
    pair(n % 100);
    n /= 100;
  }
  if (k == 1) {
    *--p = static_cast<char>('0' + n % 10);
    n /= 10;
  }
  if (digits > 0) *--p = '.';
  for (; n >= 100; n /= 100) pair(n % 100);
  if (n >= 10)
    pair(n);
  else
    *--p = static_cast<char>('0' + n);
  if (std::signbit(value)) *--p = '-';  // printf keeps the sign of -0.0 and of values that round to 0
  out.append(p, buf + sizeof buf);
}

/// `value` in scientific notation with `digits` decimals (e.g. 2 → "1.23e-04").
inline void append_scientific(std::string& out, double value, int digits) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, value, std::chars_format::scientific, digits);
  out.append(buf, r.ptr);
}

/// append_fixed without the sign of a number printed as zero ("-0.000" → "0.000"): the rows of
/// trajectory.csv and trajectory.oem never show a negative zero.
inline void append_fixed_unsigned_zero(std::string& out, double value, int digits) {
  const std::size_t start = out.size();
  append_fixed(out, value, digits);
  if (out[start] != '-') return;
  for (std::size_t i = start + 1; i < out.size(); ++i)
    if (out[i] != '0' && out[i] != '.') return;
  out.erase(start, 1);  // only zeros (and the point) after the sign
}

/// append_scientific without the sign of a number printed as zero: only ±0 print a zero
/// mantissa ("-0.00e+00"), every other double has a non-zero leading digit.
inline void append_scientific_unsigned_zero(std::string& out, double value, int digits) {
  append_scientific(out, value == 0.0 ? 0.0 : value, digits);
}

/// A sample's six state numbers as its rows print them: x, y, z [km] with 9 decimals, vx, vy, vz
/// [km/s] with 12 (append_fixed_unsigned_zero of the SI values / 1000), comma-separated.
/// trajectory.csv and trajectory.oem print the same six numbers for every sample, one writer after
/// the other: the text of the last state is kept (compared bit for bit; per thread, as sweeps run
/// cases side by side), so each sample's numbers are formatted once.
inline const std::string& state_km_text(const std::array<double, 6>& x_si) {
  struct Last {
    std::array<double, 6> x{};
    bool valid = false;
    std::string text;
  };
  thread_local Last last;
  if (!last.valid || std::memcmp(last.x.data(), x_si.data(), sizeof last.x) != 0) {
    last.text.clear();
    for (int k = 0; k < 6; ++k) {
      if (k > 0) last.text += ',';
      append_fixed_unsigned_zero(last.text, x_si[static_cast<std::size_t>(k)] / 1e3, k < 3 ? 9 : 12);
    }
    last.x = x_si;
    last.valid = true;
  }
  return last.text;
}

}  // namespace sailforce::host::detail
