// Cost of one evaluation of the gravity field (GGM03S, SphericalHarmonicField::acceleration_body_mps2)
// at 20×20, 70×70 and 180×180, and of the third-body terms (Battin form; the ERFA Moon).
//   bench_forces --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <sailforce/astro/moon.hpp>
#include <sailforce/astro/third_body.hpp>
#include <sailforce/geopotential/field.hpp>
#include <string>

namespace {

const std::string kShipped = std::string(SAILFORCE_SOURCE_DIR) + "/share/gravity/ggm03s.txt.gz";

void BM_GravityField(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const sailforce::geopotential::SphericalHarmonicField field(
      sailforce::geopotential::read_field_coefficients(kShipped, n, n));
  Eigen::Vector3d r(4.1e6, -3.7e6, 4.4e6);  // |r| ≈ 7093 km, latitude ≈ 38°
  for (auto _ : state) {
    benchmark::DoNotOptimize(r);
    const Eigen::Vector3d a = field.acceleration_body_mps2(r);
    benchmark::DoNotOptimize(a);
  }
}
BENCHMARK(BM_GravityField)->Arg(20)->Arg(70)->Arg(180);

void BM_ThirdBodyBattin(benchmark::State& state) {
  Eigen::Vector3d r(4.1e6, -3.7e6, 4.4e6), s(-2.6e10, 1.3e11, 5.7e10);
  for (auto _ : state) {
    benchmark::DoNotOptimize(r);
    const Eigen::Vector3d a = sailforce::astro::third_body_acceleration_mps2(r, s, sailforce::astro::kSunMuDe440_m3ps2);
    benchmark::DoNotOptimize(a);
  }
}
BENCHMARK(BM_ThirdBodyBattin);

void BM_MoonEraMoon98(benchmark::State& state) {
  double t = 727012869.184;
  for (auto _ : state) {
    benchmark::DoNotOptimize(t);
    const Eigen::Vector3d s = sailforce::astro::moon_position_gcrf_m(t);
    benchmark::DoNotOptimize(s);
  }
}
BENCHMARK(BM_MoonEraMoon98);

}  // namespace

BENCHMARK_MAIN();
