// The run's Sun table (host::SunTable) against the ephemeris it tabulates, called directly: the
// interpolant must agree with every ephemeris to the noise of the ephemeris's own evaluation
// (≈ 6e-14 relative for eraEpv00 near 2023, ≈ 1.7e-13 near 2079, where its time argument is
// larger), at arbitrary epochs inside an interval, at the nodes and at the arc's ends.
#include <sailforce/astro/sun.hpp>
#include <sailforce/host/environment.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <thread>
#include <vector>

namespace {

using namespace sailforce;

constexpr double kDay_s = 86400.0;

double max_relative_error(astro::SunEphemeris e, double t_begin, double span_s, int samples) {
  const host::SunTable table(e, t_begin, t_begin + span_s);
  double worst = 0.0;
  for (int k = 0; k <= samples; ++k) {
    // An irrational fraction of the span: samples fall everywhere inside the intervals.
    const double t = t_begin + span_s * std::fmod(k * 0.6180339887498949, 1.0);
    const Eigen::Vector3d exact = astro::sun_position_gcrf_m(t, e);
    worst = std::max(worst, (table.position_gcrf_m(t) - exact).norm() / exact.norm());
  }
  return worst;
}

TEST(SunTable, MatchesErfaToItsNoiseAcrossTheCentury) {
  // 12-day arcs (a 10-day run and its padding) starting in 1990, 2023 and 2089.
  for (const double t0 : {-3.1e8, 7.27e8, 2.8e9})
    EXPECT_LT(max_relative_error(astro::SunEphemeris::kErfaEpv00, t0, 12 * kDay_s, 4000), 3e-13) << "t0 = " << t0;
}

TEST(SunTable, MatchesTheAnalyticalSeries) {
  // The Almanac series goes through a precession matrix per node and Montenbruck–Gill is smooth:
  // the same bound holds.
  for (const auto e : {astro::SunEphemeris::kAlmanac, astro::SunEphemeris::kMontenbruckGill})
    EXPECT_LT(max_relative_error(e, 7.27e8, 12 * kDay_s, 2000), 3e-13);
}

TEST(SunTable, LongAndShortArcs) {
  // A year-long arc (many intervals) and one shorter than a single interval (clamped to it).
  EXPECT_LT(max_relative_error(astro::SunEphemeris::kErfaEpv00, 7.27e8, 365 * kDay_s, 4000), 3e-13);
  EXPECT_LT(max_relative_error(astro::SunEphemeris::kErfaEpv00, 7.27e8, 600.0, 200), 3e-13);
}

TEST(SunTable, ExactAtTheNodes) {
  const double t0 = 7.27e8, step = 21600.0;
  const host::SunTable table(astro::SunEphemeris::kErfaEpv00, t0, t0 + 4 * kDay_s, step);
  for (int k = 0; k <= 16; ++k) {
    const double t = t0 + k * step;
    const Eigen::Vector3d node = astro::sun_position_gcrf_m(t);
    // At a node the interpolation weights are 0 and 1: the node comes back to rounding.
    EXPECT_LT((table.position_gcrf_m(t) - node).norm() / node.norm(), 1e-15) << k;
  }
}

TEST(SunTable, SharedNodesGiveTheSameSunAsFreshOnes) {
  // Tables with one key share their nodes within the process: a table built alone, one built
  // while other threads build the same and others, and one rebuilt after more distinct tables
  // than the process keeps all give the ephemeris's nodes interpolated the same way, bit for bit.
  const double t0 = 7.27e8, t1 = t0 + 12 * kDay_s;
  const host::SunTable first(astro::SunEphemeris::kErfaEpv00, t0, t1);
  std::vector<Eigen::Vector3d> expected;
  for (int k = 0; k < 500; ++k) expected.push_back(first.position_gcrf_m(t0 + k * 2003.7));
  // At a node the cubic's weights are 0 and 1: the first table holds eraEpv00's value there.
  EXPECT_EQ(first.position_gcrf_m(t0 + 3 * 3600.0), astro::sun_position_gcrf_m(t0 + 3 * 3600.0));

  std::vector<std::thread> threads;
  std::vector<int> mismatches(4, 0);
  for (int w = 0; w < 4; ++w)
    threads.emplace_back([&, w] {
      for (int rep = 0; rep < 3; ++rep) {
        const host::SunTable other(astro::SunEphemeris::kErfaEpv00, t0 + (w + 1) * kDay_s, t1);  // another key
        const host::SunTable same(astro::SunEphemeris::kErfaEpv00, t0, t1);
        for (int k = 0; k < 500; ++k) mismatches[w] += same.position_gcrf_m(t0 + k * 2003.7) != expected[k];
        (void)other;
      }
    });
  for (auto& t : threads) t.join();
  for (int w = 0; w < 4; ++w) EXPECT_EQ(mismatches[w], 0) << "thread " << w;

  for (std::size_t j = 0; j <= host::SunTable::kSharedTables; ++j)  // evicts the first key
    const host::SunTable evict(astro::SunEphemeris::kErfaEpv00, t0 - (j + 1) * kDay_s, t1);
  const host::SunTable rebuilt(astro::SunEphemeris::kErfaEpv00, t0, t1);
  for (int k = 0; k < 500; ++k) EXPECT_EQ(rebuilt.position_gcrf_m(t0 + k * 2003.7), expected[k]) << k;
}

}  // namespace
