// core/io names: what may become a file name, a CSV field, a gnuplot string.
#include <sailforce/io/names.hpp>

#include <gtest/gtest.h>

using namespace sailforce::io;

TEST(IoNames, OnePathComponentOnly) {
  for (const char* ok : {"acs3-orbit-raising", "x y", "Ünïcode", "a.b", "...", "x'; touch PWNED; echo '"})
    EXPECT_FALSE(file_component_problem(ok)) << ok;
  for (const char* bad : {"", ".", "..", "../x", "a/b", "/abs", "a\\b", "line\nbreak", "tab\t", "cr\r", "\x7f"})
    EXPECT_TRUE(file_component_problem(bad)) << bad;
  EXPECT_TRUE(file_component_problem(std::string(201, 'a')));
  EXPECT_TRUE(file_component_problem(std::string("nul\0x", 5)));
}

TEST(IoNames, SingleLineFields) {
  EXPECT_FALSE(single_line_problem("ACS3 sail"));
  EXPECT_TRUE(single_line_problem("ACS3\nREF_FRAME = ICRF"));
  EXPECT_TRUE(single_line_problem(std::string(300, 'a')));
}

TEST(IoNames, CsvFieldsFollowRfc4180) {
  EXPECT_EQ(csv_field("optical"), "optical");
  EXPECT_EQ(csv_field("a,b"), "\"a,b\"");
  EXPECT_EQ(csv_field("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(csv_field("two\nlines"), "\"two\nlines\"");
}

TEST(IoNames, GnuplotStringsCannotEscapeTheirQuotes) {
  EXPECT_EQ(gnuplot_string("plain"), "'plain'");
  // In a single-quoted gnuplot string only '' means a quote: the label's quote
  // cannot close it.
  EXPECT_EQ(gnuplot_string("x' . system('touch PWNED') . '"), "'x'' . system(''touch PWNED'') . '''");
  EXPECT_EQ(gnuplot_string("a\nb"), "'a b'");
}

TEST(IoNames, ClipsLongValuesForMessages) {
  EXPECT_EQ(clip_for_message("short"), "short");
  const std::string m = clip_for_message(std::string(1 << 20, 'v'), 50);
  EXPECT_LT(m.size(), 80u);
  EXPECT_NE(m.find("1048576 bytes"), std::string::npos);
  // "é" is two bytes: a cut after the first must back up to the character
  // boundary.
  const std::string clipped = clip_for_message("aé" + std::string(100, 'b'), 2);
  EXPECT_EQ(clipped.substr(0, 4), "a...");
}
