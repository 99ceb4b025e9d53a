// core/io text: the fields of the comma-separated tables (attitude tables, gravity fields).
#include <sailforce/io/text.hpp>

#include <gtest/gtest.h>

#include <string_view>
#include <vector>

using namespace sailforce::io;

TEST(IoText, TrimsBlanksTabsAndACarriageReturn) {
  EXPECT_EQ(trim_blanks("  \t 1.5 \t\r"), "1.5");
  EXPECT_EQ(trim_blanks("a b"), "a b");
  EXPECT_EQ(trim_blanks(" \t\r"), "");
  EXPECT_EQ(trim_blanks(""), "");
}

TEST(IoText, SplitsAtEveryCommaAndTrimsEachField) {
  using V = std::vector<std::string_view>;
  EXPECT_EQ(split_commas("t_s, cone_deg ,clock_deg\r"), (V{"t_s", "cone_deg", "clock_deg"}));
  EXPECT_EQ(split_commas("1,,2,"), (V{"1", "", "2", ""}));
  EXPECT_EQ(split_commas(""), (V{""}));
  EXPECT_EQ(split_commas("\"a,b\""), (V{"\"a", "b\""}));  // no quoting: the tables have none
}
