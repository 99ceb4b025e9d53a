// The C++ counterpart of `sailforce.evaluate` (python/src/evaluate.cpp), per state: the scenario's
// model composed through the plugin host, the host's context with the model's declared needs
// (Dynamics::context), the sail normal given, one ForceModel::acceleration_gcrf_mps2 call. The
// same scenario as bench/python_evaluate.py (ACS3 optics, a_c = 0.045 mm/s², constant 400 W/m²
// flux or Knocke's, no shadow), at LEO states 300-2000 km in random directions with random
// normals and a different epoch per state. bench/python_evaluate.py --cxx-bench prints the
// Python per-state cost over these medians: what the binding adds per state.
//
// BM_EvaluateOneState walks 10^5 states, as many as python_evaluate.py gives evaluate(): the
// inputs (128 B a state) and results then stream from memory as they do in Python, which costs
// ≈ 20–30 ns a state over BM_EvaluateOneStateInCache, the same loop over 4096 states that stay
// in the L2 cache.
//
//   bench_evaluate --benchmark_repetitions=7
#include <sailforce/constants.hpp>
#include <sailforce/host/propagator.hpp>
#include <sailforce/host/registry.hpp>
#include <sailforce/host/run.hpp>
#include <sailforce/host/scenario.hpp>
#include <sailforce/steering/attitude.hpp>

#include <benchmark/benchmark.h>

#include <Eigen/Geometry>

#include <unistd.h>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace {

using namespace sailforce;
namespace fs = std::filesystem;

constexpr std::size_t kStreamedStates = 100000;  // python_evaluate.py's N
constexpr std::size_t kCachedStates = 4096;

struct Composed {
  host::Scenario sc;
  host::PluginRegistry reg;
  host::ComposedModels models;
  std::unique_ptr<host::Dynamics> dyn;
  EvalNeeds needs{};
  std::vector<double> t_s;
  std::vector<host::State> x;
  std::vector<Eigen::Matrix3d> frame;  // body frames whose +z is the given normal

  Composed(const std::string& model, const std::string& flux, std::size_t states) : sc(load(model, flux)) {
    reg.load(host::default_search_path({}, {}));
    models = host::compose(sc, reg, nullptr, host::default_data_dirs());
    dyn = std::make_unique<host::Dynamics>(models.forces, *models.law, sc.environment, sc.t0_tt_s, sc.tt_minus_utc_s,
                                           86400.0);
    // As evaluate(): the models' needs and the shadow it returns, the law replaced by the normal.
    auto bits = static_cast<std::uint32_t>(dyn->needs() | EvalNeeds::kSunlit | EvalNeeds::kSunFraction);
    needs = static_cast<EvalNeeds>(bits & ~static_cast<std::uint32_t>(EvalNeeds::kAttitude | EvalNeeds::kSailNormal));
    std::mt19937_64 rng(1);
    std::normal_distribution<double> g;
    std::uniform_real_distribution<double> alt(300e3, 2000e3);
    for (std::size_t i = 0; i < states; ++i) {
      const Eigen::Vector3d u = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
      const Eigen::Vector3d n = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
      const Eigen::Vector3d r = u * (kEarthRadius_m + alt(rng));
      const Eigen::Vector3d v = u.cross(n).normalized() * 7.5e3;
      t_s.push_back(86400.0 * static_cast<double>(i) / static_cast<double>(states));
      x.push_back({r.x(), r.y(), r.z(), v.x(), v.y(), v.z()});
      frame.push_back(steering::rotation_about_normal(n));  // as evaluate()
    }
  }

  static host::Scenario load(const std::string& model, const std::string& flux) {
    const fs::path file =
        fs::temp_directory_path() / ("sailforce-bench-evaluate-" + std::to_string(::getpid()) + ".toml");
    {
      std::ofstream f(file);
      f << "name = \"bench\"\n[epoch]\nutc = \"2023-01-15T00:00:00\"\n"
        << "[orbit]\naltitude_km = 715.0\ninclination_deg = 98.249\nltan_h = 12.0\n"
        << "[spacecraft]\ncharacteristic_acceleration_mm_s2 = 0.045\noptics = \"acs3\"\n"
        << "[attitude]\nlaw = \"orbit-raising\"\n[environment]\nshadow = \"none\"\n"
        << "[[forces]]\nmodel = \"" << model << "\"\nflux = \"" << flux << "\"\n"
        << (flux == "constant" ? "albedo_W_m2 = 150.0\ninfrared_W_m2 = 250.0\n" : "")
        << "[propagation]\nduration_days = 1.0\n";
    }
    host::Scenario sc = host::load_scenario(file);
    fs::remove(file);
    return sc;
  }
};

void evaluate_one_state(benchmark::State& st, const char* model, const char* flux, std::size_t states) {
  const auto c = std::make_unique<Composed>(model, flux, states);  // outside the timed loop
  const ForceModel& m = *c->models.forces.at(0).instance;
  std::size_t i = 0;
  for (auto _ : st) {
    EvalContext ctx = c->dyn->context(c->t_s[i], c->x[i], c->needs);
    ctx.rot_gcrf_from_body = c->frame[i];
    benchmark::DoNotOptimize(m.acceleration_gcrf_mps2(ctx));
    i = i + 1 == states ? 0 : i + 1;
  }
}

void BM_EvaluateOneState(benchmark::State& st, const char* model, const char* flux) {
  evaluate_one_state(st, model, flux, kStreamedStates);
}
void BM_EvaluateOneStateInCache(benchmark::State& st, const char* model, const char* flux) {
  evaluate_one_state(st, model, flux, kCachedStates);
}
BENCHMARK_CAPTURE(BM_EvaluateOneState, optical_constant, "prp.spherical.optical", "constant");
BENCHMARK_CAPTURE(BM_EvaluateOneState, ideal_constant, "prp.spherical.ideal", "constant");
BENCHMARK_CAPTURE(BM_EvaluateOneState, optical_knocke, "prp.spherical.optical", "knocke");
BENCHMARK_CAPTURE(BM_EvaluateOneState, ideal_knocke, "prp.spherical.ideal", "knocke");
BENCHMARK_CAPTURE(BM_EvaluateOneStateInCache, optical_constant, "prp.spherical.optical", "constant");
BENCHMARK_CAPTURE(BM_EvaluateOneStateInCache, ideal_constant, "prp.spherical.ideal", "constant");
BENCHMARK_CAPTURE(BM_EvaluateOneStateInCache, optical_knocke, "prp.spherical.optical", "knocke");
BENCHMARK_CAPTURE(BM_EvaluateOneStateInCache, ideal_knocke, "prp.spherical.ideal", "knocke");

}  // namespace

BENCHMARK_MAIN();
