// The output rows' number text (core/host/src/outputs/number_text.hpp) against the C library's
// printf, which defines the format: every character equal over random magnitudes, signs,
// negative zero, values that round across a power of ten and huge values.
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
  std::vector<double> v{0.0, -0.0, 1e-13, -1e-13, 0.5, -0.5, 0.0005, 0.0015, 9.9999999995, -9.9999999995,
                        999.9995, 7093.1363, 1.7976931348623157e308, -2.5e300, 5e-324};
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> mantissa(-10.0, 10.0);
  std::uniform_int_distribution<int> exponent(-15, 12);
  for (int i = 0; i < 20000; ++i) v.push_back(mantissa(rng) * std::pow(10.0, exponent(rng)));
  return v;
}

}  // namespace

TEST(NumberText, FixedEqualsPrintf) {
  for (const int digits : {3, 9, 12}) {
    for (const double v : values()) {
      std::string s;
      sailforce::host::detail::append_fixed(s, v, digits);
      ASSERT_EQ(s, printf_text("%.*f", digits, v)) << "value " << v << ", " << digits << " decimals";
    }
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

TEST(NumberText, AppendsWithoutTouchingWhatIsThere) {
  std::string s = "x,";
  sailforce::host::detail::append_fixed(s, -1.25, 1);
  EXPECT_EQ(s, "x,-1.2");  // round half to even on the exact binary value (-1.25 is exact)
}
