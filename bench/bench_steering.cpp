// Per-call cost of the locally optimal steering laws (model.md §9): the optical cone-angle
// optimiser alone and with the attitude construction, the ideal closed form, and the
// optimiser's construction. Inputs cycle through precomputed random geometries so that the
// branch predictor and the table cache see a realistic spread of target angles.

#include <sailforce/radiation/optics.hpp>
#include <sailforce/steering/attitude.hpp>
#include <sailforce/steering/cone_angle.hpp>

#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>
#include <random>
#include <vector>

namespace {

using namespace sailforce::steering;

constexpr std::size_t kSamples = 4096;  // power of two

struct Geometry {
  std::vector<Eigen::Vector3d> s_hat, q_hat;
  std::vector<double> alpha_tilde;
};

const Geometry& geometry() {
  static const Geometry g = [] {
    Geometry out;
    std::mt19937_64 rng(1234);
    std::normal_distribution<double> n(0.0, 1.0);
    auto unit = [&] { return Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized(); };
    for (std::size_t i = 0; i < kSamples; ++i) {
      out.s_hat.push_back(unit());
      out.q_hat.push_back(unit());
      const Eigen::Vector3d& s = out.s_hat.back();
      const Eigen::Vector3d& q = out.q_hat.back();
      out.alpha_tilde.push_back(std::atan2(s.cross(q).norm(), s.dot(q)));
    }
    return out;
  }();
  return g;
}

const OpticalConeAngleOptimizer& acs3_optimizer() {
  static const OpticalConeAngleOptimizer opt(sailforce::radiation::optical_preset("acs3"));
  return opt;
}

void BM_OpticalOptimalConeAngle(benchmark::State& state) {
  const auto& g = geometry();
  const auto& opt = acs3_optimizer();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(opt.optimal(g.alpha_tilde[i]));
    i = (i + 1) & (kSamples - 1);
  }
}
BENCHMARK(BM_OpticalOptimalConeAngle);

// The trig-free path optimal_normal_optical() uses: from (cos α̃, sin α̃) to (cos α*, sin α*).
void BM_OpticalOptimalConeCosSin(benchmark::State& state) {
  const auto& g = geometry();
  const auto& opt = acs3_optimizer();
  std::vector<CosSin> pairs;
  for (double at : g.alpha_tilde) pairs.push_back({std::cos(at), std::sin(at)});
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(opt.optimal_cos_sin(pairs[i].cos, pairs[i].sin));
    i = (i + 1) & (kSamples - 1);
  }
}
BENCHMARK(BM_OpticalOptimalConeCosSin);

void BM_OpticalOptimalNormal(benchmark::State& state) {
  const auto& g = geometry();
  const auto& opt = acs3_optimizer();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(optimal_normal_optical(opt, g.s_hat[i], g.q_hat[i]));
    i = (i + 1) & (kSamples - 1);
  }
}
BENCHMARK(BM_OpticalOptimalNormal);

void BM_OpticalOptimalNormalAndRotation(benchmark::State& state) {
  const auto& g = geometry();
  const auto& opt = acs3_optimizer();
  std::size_t i = 0;
  for (auto _ : state) {
    const Eigen::Vector3d n = optimal_normal_optical(opt, g.s_hat[i], g.q_hat[i]);
    benchmark::DoNotOptimize(rotation_from_normal(n, g.q_hat[i]));
    i = (i + 1) & (kSamples - 1);
  }
}
BENCHMARK(BM_OpticalOptimalNormalAndRotation);

void BM_OpticalOptimalBySearch(benchmark::State& state) {
  const auto& g = geometry();
  const auto& opt = acs3_optimizer();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(opt.optimal_by_search(g.alpha_tilde[i]));
    i = (i + 1) & (kSamples - 1);
  }
}
BENCHMARK(BM_OpticalOptimalBySearch);

void BM_IdealOptimalConeAngle(benchmark::State& state) {
  const auto& g = geometry();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(ideal_optimal_cone_angle_rad(g.alpha_tilde[i]));
    i = (i + 1) & (kSamples - 1);
  }
}
BENCHMARK(BM_IdealOptimalConeAngle);

void BM_IdealOptimalNormal(benchmark::State& state) {
  const auto& g = geometry();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(optimal_normal_ideal(g.s_hat[i], g.q_hat[i]));
    i = (i + 1) & (kSamples - 1);
  }
}
BENCHMARK(BM_IdealOptimalNormal);

void BM_OpticalOptimizerConstruction(benchmark::State& state) {
  const auto sail = sailforce::radiation::optical_preset("acs3");
  for (auto _ : state) {
    OpticalConeAngleOptimizer opt(sail);
    benchmark::DoNotOptimize(opt.feather_threshold_rad());
  }
}
BENCHMARK(BM_OpticalOptimizerConstruction)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
