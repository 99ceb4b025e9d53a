// The output rows' number text (core/host/src/outputs/number_text.hpp) against the C library's
// printf, which defines the format: every character equal over random magnitudes, signs,
// negative zero, values that round across a power of ten and huge values, and values next to a
// rounding tie, where append_fixed's fast path must hand over to std::to_chars.
#include "outputs/number_text.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace {

std::string printf_text(const char* format, int digits, double v) {
  std::vector<char> buf(512);
  const int n = std::snprintf(buf.data(), buf.size(), format, digits, v);
  return std::string(buf.data(), static_cast<std::size_t>(n));
}

std::vector<double> values() {
  std::vector<double> v{0.0,
                        -0.0,
                        1e-13,
                        -1e-13,
                        0.5,
                        -0.5,
                        0.0005,
                        0.0015,
                        9.9999999995,
                        -9.9999999995,
                        999.9995,
                        7093.1363,
                        1.7976931348623157e308,
                        -2.5e300,
                        5e-324};
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> mantissa(-10.0, 10.0);
  std::uniform_int_distribution<int> exponent(-15, 12);
  for (int i = 0; i < 20000; ++i) v.push_back(mantissa(rng) * std::pow(10.0, exponent(rng)));
  return v;
}

}  // namespace

TEST(NumberText, FixedEqualsPrintf) {
  for (const int digits : {0, 1, 2, 3, 6, 9, 10, 12, 15}) {
    for (const double v : values()) {
      std::string s;
      sailforce::host::detail::append_fixed(s, v, digits);
      ASSERT_EQ(s, printf_text("%.*f", digits, v)) << "value " << v << ", " << digits << " decimals";
    }
  }
}

// Values within a few ulps of d-decimal ties (k + 1/2)·10^-d, at the rows' magnitudes (km, km/s,
// degrees, seconds) and near the fast path's 2^50 limit: the multiplication by 10^d can land on
// the wrong side of the tie, and only the exact conversion decides.
TEST(NumberText, FixedNextToRoundingTiesEqualsPrintf) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (const int digits : {0, 1, 3, 9, 12, 15}) {
    const double scale = std::pow(10.0, digits);
    for (const double magnitude : {1e-3, 1.0, 7.5, 360.0, 7093.0, 86400.0, 1e6, 1.1e15 / scale}) {
      for (int i = 0; i < 400; ++i) {
        const double tie = (std::floor(magnitude * unit(rng) * scale) + 0.5) / scale;
        double v = tie;
        for (int k = 0; k < 4; ++k) v = std::nextafter(v, 0.0);
        for (int k = 0; k < 9; ++k, v = std::nextafter(v, 1e300)) {
          for (const double s : {v, -v}) {
            std::string text;
            sailforce::host::detail::append_fixed(text, s, digits);
            ASSERT_EQ(text, printf_text("%.*f", digits, s)) << "value " << s << ", " << digits << " decimals";
          }
        }
      }
    }
  }
}

TEST(NumberText, FixedOfNonFiniteEqualsToChars) {
  for (const double v : {std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                         std::numeric_limits<double>::quiet_NaN()}) {
    std::string fast, exact;
    sailforce::host::detail::append_fixed(fast, v, 9);
    sailforce::host::detail::append_fixed_exact(exact, v, 9);
    EXPECT_EQ(fast, exact);
  }
}

TEST(NumberText, ScientificEqualsPrintf) {
  for (const int digits : {10, 12}) {
    for (const double v : values()) {
      std::string s;
      sailforce::host::detail::append_scientific(s, v, digits);
      ASSERT_EQ(s, printf_text("%.*e", digits, v)) << "value " << v << ", " << digits << " decimals";
    }
  }
}

// The row writers' variants: printf's text without the sign of a number printed as zero,
// everything else unchanged.
std::string without_negative_zero(std::string text) {
  const std::string mantissa = text.substr(0, text.find_first_of("eE"));
  if (text.size() > 1 && text[0] == '-' && mantissa.find_first_not_of("-0.") == std::string::npos) text.erase(0, 1);
  return text;
}

TEST(NumberText, UnsignedZeroVariantsDropOnlyTheSignOfZero) {
  std::vector<double> v = values();
  for (const double tiny : {1e-16, 4e-13, 5e-13, 6e-13, 5e-10, 5e-4}) v.insert(v.end(), {tiny, -tiny});
  for (const int digits : {0, 3, 9, 12}) {
    for (const double x : v) {
      std::string fixed = "x,";
      sailforce::host::detail::append_fixed_unsigned_zero(fixed, x, digits);
      ASSERT_EQ(fixed, "x," + without_negative_zero(printf_text("%.*f", digits, x))) << "value " << x;
      std::string sci = "x,";
      sailforce::host::detail::append_scientific_unsigned_zero(sci, x, digits);
      ASSERT_EQ(sci, "x," + without_negative_zero(printf_text("%.*e", digits, x))) << "value " << x;
    }
  }
}

TEST(NumberText, AppendsWithoutTouchingWhatIsThere) {
  std::string s = "x,";
  sailforce::host::detail::append_fixed(s, -1.25, 1);
  EXPECT_EQ(s, "x,-1.2");  // round half to even on the exact binary value (-1.25 is exact)
}
