// Long check (label `long`: `bash scripts/test.sh -L long`, ≈ 2 min on 2 cores): one start date
// of the paper's grid, paper-fig3-fast-january.toml (48 LTANs × 2 laws × 4 models, 10 days each),
// held against the paper's own figures (Carzana et al., §3 and Fig. 3), not against our output:
// every analytical model's largest ε_rel below the paper's maximum for that law and model, and the
// paper's ranking — the optical model closer to the reference than the ideal one, and the ideal
// closer than neglecting PRP — in the median over the LTANs.
#include "sweep_test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

using namespace sailforce::test;

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

TEST(PaperSweep, OneStartDateStaysWithinThePapersRangesAndRanking) {
  const fs::path dir = fresh_dir("paper_january");
  ASSERT_EQ(run({SAILPROP_EXE, "--log-level", "warn", "sweep",
                 std::string(SAILFORCE_SOURCE_DIR) + "/share/sweeps/paper-fig3-fast-january.toml", "-o", dir.string()},
                dir / "log.txt"),
            0)
      << "see " << dir / "log.txt";
  const auto cases = read_csv(dir / "cases.csv");
  ASSERT_EQ(cases.size(), 48u * 2u * 4u);
  for (const auto& c : cases) EXPECT_EQ(c.at("status"), "completed") << c.at("case_id");

  std::map<std::string, std::vector<double>> eps;  // "law|model" → ε_rel [%] over the LTANs
  for (const auto& e : read_csv(dir / "errors.csv")) {
    const double v = std::stod(e.at("eps_rel_percent"));
    ASSERT_TRUE(std::isfinite(v) && v >= 0.0) << e.at("law") << " " << e.at("model") << " " << e.at("ltan_h");
    eps[e.at("law") + "|" + e.at("model")].push_back(v);
  }
  // The paper's maxima over its 12 start dates [%] (orbit raising: optical 0.2–1.1, ideal ≤ 5,
  // neglected ≤ 12; inclination change: ≤ 3.4, ≤ 19.2, ≤ 55).
  const std::map<std::string, double> paper_max = {
      {"orbit-raising|optical", 1.1},      {"orbit-raising|ideal", 5.0},       {"orbit-raising|none", 12.0},
      {"inclination-change|optical", 3.4}, {"inclination-change|ideal", 19.2}, {"inclination-change|none", 55.0}};
  for (const auto& [key, bound] : paper_max) {
    ASSERT_EQ(eps[key].size(), 48u) << key;
    EXPECT_LE(*std::max_element(eps[key].begin(), eps[key].end()), bound) << key;
  }
  for (const std::string law : {"orbit-raising", "inclination-change"}) {
    const double opt = median(eps[law + "|optical"]), ideal = median(eps[law + "|ideal"]),
                 none = median(eps[law + "|none"]);
    EXPECT_LT(opt, ideal) << law;
    EXPECT_LT(ideal, none) << law;
    for (double v : eps[law + "|gridded"]) EXPECT_EQ(v, 0.0) << law;  // the reference against itself
  }
  fs::remove_all(dir);
}

}  // namespace
