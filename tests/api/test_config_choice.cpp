// ConfigView::choice returning an enumerator: the value of each name, the fallback when the key
// is absent, and the same error as the string form (file:line, key, value, the names in the
// order given, "did you mean"), checked against messages written out here.
#include <sailforce/config.hpp>

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace {
using sailforce::ChoiceOption;
using sailforce::ConfigError;
using sailforce::ConfigNode;
using sailforce::ConfigView;

enum class Shape { kDisc, kSquare, kKite };

ConfigNode table_with(const std::string& key, ConfigNode value) {
  ConfigNode t = ConfigNode::table({"sail.toml", 3, 1});
  t.set(key, std::move(value));
  return t;
}

std::string error_of(const auto& call) {
  try {
    (void)call();
  } catch (const ConfigError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no ConfigError";
  return {};
}

TEST(ConfigChoice, EachNameGivesItsEnumeratorAndAbsenceTheFallback) {
  for (const auto& [name, want] : std::vector<std::pair<std::string, Shape>>{
           {"disc", Shape::kDisc}, {"square", Shape::kSquare}, {"kite", Shape::kKite}}) {
    const ConfigNode t = table_with("shape", ConfigNode::string(name, {"sail.toml", 4, 9}));
    const ConfigView v(&t, "sail");
    EXPECT_EQ(
        v.choice("shape", {{"disc", Shape::kDisc}, {"square", Shape::kSquare}, {"kite", Shape::kKite}}, Shape::kDisc),
        want)
        << name;
  }
  const ConfigNode empty = ConfigNode::table();
  EXPECT_EQ(ConfigView(&empty, "sail").choice("shape", {{"disc", Shape::kDisc}, {"kite", Shape::kKite}}, Shape::kKite),
            Shape::kKite);
  // Two spellings of one enumerator (a synonym) are both accepted.
  const ConfigNode t = table_with("shape", ConfigNode::string("round"));
  EXPECT_EQ(ConfigView(&t, "sail").choice("shape", {{"disc", Shape::kDisc}, {"round", Shape::kDisc}}, Shape::kKite),
            Shape::kDisc);
}

TEST(ConfigChoice, UnknownNameFailsLikeTheStringChoice) {
  const ConfigNode t = table_with("shape", ConfigNode::string("sqare", {"sail.toml", 4, 9}));
  const ConfigView v(&t, "sail");
  const std::vector<ChoiceOption<Shape>> options = {
      {"disc", Shape::kDisc}, {"square", Shape::kSquare}, {"kite", Shape::kKite}};
  const std::string want =
      "sail.toml:4: sail: \"shape\" = \"sqare\": must be one of: disc, square, kite (did you mean \"square\"?)";
  EXPECT_EQ(error_of([&] { return v.choice("shape", options, Shape::kDisc); }), want);
  EXPECT_EQ(error_of([&] { return v.choice("shape", {"disc", "square", "kite"}, "disc"); }), want);
  // Nothing close: the list without a suggestion.
  const ConfigNode far = table_with("shape", ConfigNode::string("hexagonal", {"sail.toml", 5, 9}));
  EXPECT_EQ(error_of([&] { return ConfigView(&far, "sail").choice("shape", options, Shape::kDisc); }),
            "sail.toml:5: sail: \"shape\" = \"hexagonal\": must be one of: disc, square, kite");
}

TEST(ConfigChoice, ANonStringValueIsATypeError) {
  const ConfigNode t = table_with("shape", ConfigNode::integer(2, {"sail.toml", 4, 9}));
  EXPECT_EQ(error_of([&] {
              return ConfigView(&t, "sail").choice("shape", {{"disc", Shape::kDisc}}, Shape::kDisc);
            }),
            "sail.toml:4: sail: \"shape\" = 2: must be a string, found an integer");
}

}  // namespace
