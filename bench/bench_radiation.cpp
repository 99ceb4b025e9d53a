// Micro-benchmarks of sailforce::radiation: the per-call costs inside a force evaluation.
// Inputs cycle through a small table of LEO positions and attitudes (both view-factor cases, both
// faces towards the Earth) so that neither branch prediction nor constant folding flatters them.

#include <sailforce/constants.hpp>
#include <sailforce/radiation/flat_plate.hpp>
#include <sailforce/radiation/optics.hpp>
#include <sailforce/radiation/spherical_prp.hpp>
#include <sailforce/radiation/view_factors.hpp>

#include <benchmark/benchmark.h>

#include <Eigen/Geometry>

#include <array>
#include <cmath>
#include <cstddef>
#include <random>

namespace {

using sailforce::kEarthRadius_m;
namespace rad = sailforce::radiation;

constexpr std::size_t kCases = 64;  // power of two

struct Inputs {
  std::array<Eigen::Vector3d, kCases> r_m;
  std::array<Eigen::Vector3d, kCases> n_hat;
  std::array<Eigen::Vector3d, kCases> s_hat;
  std::array<double, kCases> h;
  std::array<double, kCases> cos_pca;
};

Eigen::Vector3d random_unit(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  return Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
}

const Inputs& inputs() {
  static const Inputs in = [] {
    Inputs v;
    std::mt19937_64 rng(20240601);
    std::uniform_real_distribution<double> alt(300e3, 2000e3);
    for (std::size_t i = 0; i < kCases; ++i) {
      v.r_m[i] = (kEarthRadius_m + alt(rng)) * random_unit(rng);
      v.n_hat[i] = random_unit(rng);
      Eigen::Vector3d s = random_unit(rng);
      if (s.dot(v.n_hat[i]) < 0.0) s = -s;  // model convention n̂·ŝ ≥ 0
      v.s_hat[i] = s;
      v.h[i] = kEarthRadius_m / v.r_m[i].norm();
      v.cos_pca[i] = std::abs(v.n_hat[i].dot(v.r_m[i].normalized()));
    }
    return v;
  }();
  return in;
}

const rad::OpticalSail kAcs3 = rad::optical_preset("acs3");
const rad::SailResponse kAcs3Response = rad::sail_response(kAcs3);
constexpr double kAc_mps2 = 4.5e-5;
constexpr double kFlux_wpm2 = 400.0;

void BM_SphericalOpticalPrp(benchmark::State& state) {
  const Inputs& in = inputs();
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t j = i++ & (kCases - 1);
    auto res = rad::spherical_prp(in.r_m[j], in.n_hat[j], kAcs3Response, kFlux_wpm2, kAc_mps2);
    benchmark::DoNotOptimize(res);
  }
}
BENCHMARK(BM_SphericalOpticalPrp);

void BM_SphericalOpticalPrpFromOptics(benchmark::State& state) {
  const Inputs& in = inputs();
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t j = i++ & (kCases - 1);
    auto res = rad::spherical_prp(in.r_m[j], in.n_hat[j], kAcs3, kFlux_wpm2, kAc_mps2);
    benchmark::DoNotOptimize(res);
  }
}
BENCHMARK(BM_SphericalOpticalPrpFromOptics);

void BM_SphericalIdealPrp(benchmark::State& state) {
  const Inputs& in = inputs();
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t j = i++ & (kCases - 1);
    Eigen::Vector3d a = rad::ideal_spherical_prp_mps2(in.r_m[j], in.n_hat[j], kFlux_wpm2, kAc_mps2);
    benchmark::DoNotOptimize(a);
  }
}
BENCHMARK(BM_SphericalIdealPrp);

void BM_Srp(benchmark::State& state) {
  const Inputs& in = inputs();
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t j = i++ & (kCases - 1);
    Eigen::Vector3d a = rad::srp_acceleration_mps2(kAcs3, kAc_mps2, in.n_hat[j], in.s_hat[j]);
    benchmark::DoNotOptimize(a);
  }
}
BENCHMARK(BM_Srp);

void BM_SrpPrecomputedResponse(benchmark::State& state) {
  const Inputs& in = inputs();
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t j = i++ & (kCases - 1);
    Eigen::Vector3d a = rad::srp_acceleration_mps2(kAcs3Response, kAc_mps2, in.n_hat[j], in.s_hat[j]);
    benchmark::DoNotOptimize(a);
  }
}
BENCHMARK(BM_SrpPrecomputedResponse);

void BM_ViewFactors(benchmark::State& state) {
  const Inputs& in = inputs();
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t j = i++ & (kCases - 1);
    rad::ViewFactors f = rad::view_factors(in.h[j], in.cos_pca[j]);
    benchmark::DoNotOptimize(f);
  }
}
BENCHMARK(BM_ViewFactors);

void BM_SpecularViewFactors(benchmark::State& state) {
  const Inputs& in = inputs();
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t j = i++ & (kCases - 1);
    rad::SpecularViewFactors f = rad::specular_view_factors(in.h[j], in.cos_pca[j]);
    benchmark::DoNotOptimize(f);
  }
}
BENCHMARK(BM_SpecularViewFactors);

void BM_FlatPlateResponse(benchmark::State& state) {
  const Inputs& in = inputs();
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t j = i++ & (kCases - 1);
    // l̂ of either sign so that both faces are exercised.
    Eigen::Vector3d f = rad::flat_plate_response(kAcs3Response, in.n_hat[j], in.s_hat[j ^ 1]);
    benchmark::DoNotOptimize(f);
  }
}
BENCHMARK(BM_FlatPlateResponse);

}  // namespace

BENCHMARK_MAIN();
