// Cost of one gridded-map PRP evaluation (sailforce::earth::gridded_prp on the shipped CERES OLR
// and albedo maps, bilinear, linear in time) at several resolutions, against the optical
// spherical model (Eq. 18 alone, and Eq. 18 with its map-zonal flux, which is what
// prp.spherical.optical costs in the sweep). Inputs cycle through 64 states at 715 km (random
// positions, attitudes, Sun directions: both faces towards the Earth, lit and dark caps). After
// the runs the program prints each benchmark's time as a ratio to the spherical baseline.
//
//   bench_gridded --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
// (the ratios use the median when repetitions are on). Maps are read from the source tree's
// share/, or from $SAILFORCE_DATA_DIR. The rings read them from the interleaved store as
// prp.gridded does on this CPU; GRIDDED_APART=1 reads the two maps apart instead.

#include <sailforce/constants.hpp>
#include <sailforce/earth/gridded_prp.hpp>
#include <sailforce/earth/knocke.hpp>
#include <sailforce/earth/maps.hpp>
#include <sailforce/earth/zonal_fit.hpp>
#include <sailforce/radiation/optics.hpp>
#include <sailforce/radiation/spherical_prp.hpp>

#include <benchmark/benchmark.h>

#include "gridded_bench_support.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace {

using namespace sailforce;
using Eigen::Vector3d;

constexpr std::size_t kCases = 64;     // power of two
constexpr double kTutc = 727012800.0;  // 2023-01-15T00:00 UTC

struct Inputs {
  std::array<Vector3d, kCases> r_m, n_hat, sun_hat;
};
constexpr std::size_t kOrbitCases = 4096;  // power of two
using OrbitInputs = gridded_bench::Orbit;

Vector3d random_unit(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  return Vector3d(g(rng), g(rng), g(rng)).normalized();
}

const Inputs& inputs() {
  static const Inputs in = [] {
    Inputs v;
    std::mt19937_64 rng(20240601);
    for (std::size_t i = 0; i < kCases; ++i) {
      v.r_m[i] = (kEarthRadius_m + 715e3) * random_unit(rng);
      v.n_hat[i] = random_unit(rng);
      v.sun_hat[i] = random_unit(rng);
    }
    return v;
  }();
  return in;
}

// The along-orbit workload (gridded_bench_support.hpp): 5.7 h of states 5 s apart, as in a
// propagation (an integrator step evaluates the model a few times within seconds).
const OrbitInputs& orbit_inputs() {
  static const OrbitInputs in = gridded_bench::bench_orbit(kOrbitCases);
  return in;
}

struct Maps {
  std::unique_ptr<earth::EarthMap> olr, albedo;
  std::unique_ptr<earth::PairedMonthMap> polr, palb;
  std::unique_ptr<earth::InterleavedMonthMaps> both;  // as prp.gridded builds it
  earth::FluxModel zonal;
};

const Maps& maps() {
  static const Maps m = [] {
    const char* env = std::getenv("SAILFORCE_DATA_DIR");
    const std::string dir = env ? env : std::string(SAILFORCE_SOURCE_DIR) + "/share";
    Maps x;
    x.olr = std::make_unique<earth::EarthMap>(earth::EarthMap::load(dir + "/" + earth::kShippedOlrMap));
    x.albedo = std::make_unique<earth::EarthMap>(earth::EarthMap::load(dir + "/" + earth::kShippedAlbedoMap));
    x.polr = std::make_unique<earth::PairedMonthMap>(*x.olr, earth::SpatialInterpolation::kBilinear);
    x.palb = std::make_unique<earth::PairedMonthMap>(*x.albedo, earth::SpatialInterpolation::kBilinear);
    x.both = std::make_unique<earth::InterleavedMonthMaps>(*x.polr, *x.palb);
    x.zonal.kind = earth::FluxModelKind::kMapZonal;
    x.zonal.zonal_olr = std::make_shared<const earth::ZonalFitSeries>(earth::fit_zonal_series(*x.olr, 2));
    x.zonal.zonal_albedo = std::make_shared<const earth::ZonalFitSeries>(earth::fit_zonal_series(*x.albedo, 2));
    return x;
  }();
  return m;
}

// Both shipped maps, bilinear, blended for kTutc (the Sun direction is set per case).
earth::GriddedExitance shipped_exitance(const Maps& m) {
  earth::GriddedExitance ex;
  ex.olr = m.polr.get();
  ex.albedo = m.palb.get();
  if (!std::getenv("GRIDDED_APART") && earth::InterleavedMonthMaps::faster_here()) ex.interleaved = m.both.get();
  ex.olr_blend = ex.albedo_blend =
      earth::month_blend(earth::fractional_month_from_utc_seconds(kTutc), 12, earth::TimeInterpolation::kLinear);
  return ex;
}

const radiation::SailResponse kAcs3 = radiation::sail_response(radiation::optical_preset("acs3"));

void BM_Gridded(benchmark::State& state) {
  const Maps& m = maps();
  const Inputs& in = inputs();
  const earth::GriddedQuadrature q({static_cast<int>(state.range(0)), static_cast<int>(state.range(1))});
  earth::GriddedExitance ex = shipped_exitance(m);
  std::size_t i = 0;
  long elements = 0;
  for (auto _ : state) {
    const std::size_t k = i++ & (kCases - 1);
    ex.sun_hat_gcrf = in.sun_hat[k];
    const earth::GriddedPrp p = earth::gridded_prp(in.r_m[k], in.n_hat[k], kAcs3, 4.5e-5, ex, q);
    elements += p.elements;
    benchmark::DoNotOptimize(p.acceleration_mps2);
  }
  state.counters["elements"] = benchmark::Counter(static_cast<double>(elements) / state.iterations());
}
BENCHMARK(BM_Gridded)
    ->ArgNames({"n_beta", "n_psi"})
    ->Args({8, 16})
    ->Args({12, 24})
    ->Args({16, 32})
    ->Args({24, 48})
    ->Args({32, 64})
    ->Args({48, 96});

void BM_GriddedAlongOrbit(benchmark::State& state) {
  const Maps& m = maps();
  const OrbitInputs& in = orbit_inputs();
  const earth::GriddedQuadrature q({static_cast<int>(state.range(0)), static_cast<int>(state.range(1))});
  earth::GriddedExitance ex = shipped_exitance(m);
  ex.sun_hat_gcrf = in.sun_hat;
  std::size_t i = 0;
  long elements = 0;
  for (auto _ : state) {
    const std::size_t k = i++ & (kOrbitCases - 1);
    const earth::GriddedPrp p = earth::gridded_prp(in.r_m[k], in.n_hat[k], kAcs3, 4.5e-5, ex, q);
    elements += p.elements;
    benchmark::DoNotOptimize(p.acceleration_mps2);
  }
  state.counters["elements"] = benchmark::Counter(static_cast<double>(elements) / state.iterations());
}
BENCHMARK(BM_GriddedAlongOrbit)
    ->ArgNames({"n_beta", "n_psi"})
    ->Args({8, 16})
    ->Args({12, 24})
    ->Args({16, 32})
    ->Args({24, 48})
    ->Args({32, 64});

// The cell scheme (GriddedScheme::kCells, prp.gridded's quadrature = "cells") over the given
// states of the orbit, in turn.
void cells_over(benchmark::State& state, const earth::GriddedCellRule& rule, const std::vector<std::size_t>& states) {
  const OrbitInputs& in = orbit_inputs();
  const earth::GriddedQuadrature q({16, 32}, earth::GriddedScheme::kCells, rule);
  earth::GriddedExitance ex = shipped_exitance(maps());
  ex.sun_hat_gcrf = in.sun_hat;
  std::size_t i = 0;
  long elements = 0;
  for (auto _ : state) {
    const std::size_t k = states[i++ % states.size()];
    const earth::GriddedPrp p = earth::gridded_prp(in.r_m[k], in.n_hat[k], kAcs3, 4.5e-5, ex, q);
    elements += p.elements;
    benchmark::DoNotOptimize(p.acceleration_mps2);
  }
  state.counters["elements"] = benchmark::Counter(static_cast<double>(elements) / state.iterations());
}

// All states along the orbit; Arg: Gauss latitudes per row band.
void BM_GriddedCellsAlongOrbit(benchmark::State& state) {
  earth::GriddedCellRule rule;
  rule.lat_order = static_cast<int>(state.range(0));
  std::vector<std::size_t> all(kOrbitCases);
  for (std::size_t k = 0; k < kOrbitCases; ++k) all[k] = k;
  cells_over(state, rule, all);
}
BENCHMARK(BM_GriddedCellsAlongOrbit)->ArgName("lat_order")->Arg(2);

// The states whose sail latitude lies in [10 k, 10 k + 10)° (k: the Arg): how the cells' cost
// splits between the elements (more towards the poles, where a line crosses more columns) and the
// per-line and per-kink work (about the same everywhere).
void BM_GriddedCellsLatitudeBand(benchmark::State& state) {
  const OrbitInputs& in = orbit_inputs();
  const double lo_deg = 10.0 * static_cast<double>(state.range(0)), hi_deg = lo_deg + 10.0;
  std::vector<std::size_t> picked;
  for (std::size_t k = 0; k < in.r_m.size(); ++k) {
    const double lat_deg = std::abs(std::asin(in.r_m[k].normalized().z())) / kDegToRad;
    if (lat_deg >= lo_deg && lat_deg < hi_deg) picked.push_back(k);
  }
  if (picked.empty()) {
    state.SkipWithError("no orbit state in this latitude band");
    return;
  }
  cells_over(state, earth::GriddedCellRule{}, picked);
}
BENCHMARK(BM_GriddedCellsLatitudeBand)->ArgName("lat_band_10deg")->DenseRange(0, 7);

// Eq. 18 alone (the flux given).
void BM_SphericalOptical(benchmark::State& state) {
  const Inputs& in = inputs();
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i++ & (kCases - 1);
    benchmark::DoNotOptimize(radiation::spherical_prp(in.r_m[k], in.n_hat[k], kAcs3, 240.0, 4.5e-5).acceleration_mps2);
  }
}
BENCHMARK(BM_SphericalOptical);

// Eq. 18 with the map-zonal flux S (what one prp.spherical.optical evaluation costs in the sweep).
void BM_SphericalOpticalMapZonal(benchmark::State& state) {
  const Maps& m = maps();
  const Inputs& in = inputs();
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i++ & (kCases - 1);
    const double s = earth::planetary_flux(m.zonal, in.r_m[k], 1.496e11 * in.sun_hat[k], kTutc).total_wpm2();
    benchmark::DoNotOptimize(radiation::spherical_prp(in.r_m[k], in.n_hat[k], kAcs3, s, 4.5e-5).acceleration_mps2);
  }
}
BENCHMARK(BM_SphericalOpticalMapZonal);

// Console output as usual, plus a copy of each run's time for the ratio table.
class RatioReporter final : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& r : runs) {
      if (r.run_type == Run::RT_Aggregate && r.aggregate_name != "median") continue;
      times_ns[r.run_name.function_name + (r.run_name.args.empty() ? "" : "/" + r.run_name.args)] =
          r.GetAdjustedCPUTime();  // ns (default time unit); CPU time: the machine may be shared
    }
  }
  std::map<std::string, double> times_ns;
};

}  // namespace

int main(int argc, char** argv) {
  // --benchmark_format=json or csv (scripts/bench.sh reads JSON): the library's own reporter, no
  // ratio table (a display reporter passed in would print the console format whatever the flag).
  bool console = true;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg.rfind("--benchmark_format=", 0) == 0 && arg != "--benchmark_format=console") console = false;
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  if (!console) {
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
  }
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  const auto base = reporter.times_ns.find("BM_SphericalOpticalMapZonal");
  const auto eq18 = reporter.times_ns.find("BM_SphericalOptical");
  if (base != reporter.times_ns.end() && eq18 != reporter.times_ns.end()) {
    std::printf("\n%-36s %12s %14s %12s\n", "benchmark", "ns/eval", "x map-zonal", "x Eq.18");
    for (const auto& [name, t] : reporter.times_ns)
      std::printf("%-36s %12.1f %14.1f %12.1f\n", name.c_str(), t, t / base->second, t / eq18->second);
  }
  benchmark::Shutdown();
  return 0;
}
