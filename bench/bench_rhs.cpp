// The whole right-hand side of the default job (share/scenarios/acs3-orbit-raising.toml: gravity
// + optical SRP + optical PRP + the optimal orbit-raising law), composed through the plugin host
// exactly as `sailprop run` composes it, evaluated at states along the orbit; its parts (context
// filling, Sun table, Earth rotation, shadow, attitude law, each model) for the budget table in
// README "Benchmarks"; and a bare Boost.Odeint dopri5 two-body propagation of the job's span and
// tolerance, the floor any force model sits on (scripts/bench.sh prints the ratio to it).
//
//   bench_rhs --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
// The scenario is read from the source tree's share/ (or $SAILFORCE_SCENARIO); plugins from
// <bin>/../lib/sailforce/plugins-<abi> like sailprop.

#include <sailforce/host/propagator.hpp>
#include <sailforce/host/registry.hpp>
#include <sailforce/host/run.hpp>
#include <sailforce/host/scenario.hpp>
#include <sailforce/radiation/shadow.hpp>

#include <benchmark/benchmark.h>
#include <boost/numeric/odeint.hpp>

#include <cmath>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

namespace {

using namespace sailforce;
using host::State;

std::string scenario_file() {
  const char* env = std::getenv("SAILFORCE_SCENARIO");
  return env ? env : SAILFORCE_SOURCE_DIR "/share/scenarios/acs3-orbit-raising.toml";
}

/// The composed default job and 128 states along its first orbits (the integrator's own output,
/// every 47 s: lit and shadowed arcs, both PRP cases).
struct Job {
  host::Scenario sc;
  host::PluginRegistry reg;
  host::ComposedModels models;
  std::unique_ptr<host::Dynamics> dyn;
  std::vector<double> t_s;
  std::vector<State> x;
  std::vector<EvalContext> ctx;  // full contexts at those states

  Job() : sc(host::load_scenario(scenario_file())) {
    reg.load(host::default_search_path({}, {}));
    models = host::compose(sc, reg, nullptr, host::default_data_dirs());
    dyn = std::make_unique<host::Dynamics>(models.forces, *models.law, sc.environment, sc.t0_tt_s, sc.tt_minus_utc_s,
                                           sc.propagation.duration_s);
    host::PropagationSettings ps = sc.propagation;
    ps.output_step_s = 47.0;
    ps.duration_s = 47.0 * 127;
    host::propagate(*dyn, sc.orbit.state, ps, [&](double t, const State& s) {
      t_s.push_back(t);
      x.push_back(s);
    });
    for (std::size_t i = 0; i < x.size(); ++i) ctx.push_back(dyn->context(t_s[i], x[i]));
  }
};

Job& job() {
  static Job j;
  return j;
}

// Per-evaluation time: one iteration is one call, cycling through the states.
template <class F>
void cycle(benchmark::State& st, F&& f) {
  const std::size_t n = job().x.size();
  std::size_t i = 0;
  for (auto _ : st) {
    f(i);
    i = i + 1 == n ? 0 : i + 1;
  }
}

void BM_RhsWhole(benchmark::State& st) {
  Job& j = job();
  State dxdt{};
  cycle(st, [&](std::size_t i) {
    (*j.dyn)(j.x[i], dxdt, j.t_s[i]);
    benchmark::DoNotOptimize(dxdt);
  });
}
BENCHMARK(BM_RhsWhole);

// The context the right-hand side fills: only what the composed models declare.
void BM_RhsContextNeeded(benchmark::State& st) {
  Job& j = job();
  cycle(st, [&](std::size_t i) { benchmark::DoNotOptimize(j.dyn->context(j.t_s[i], j.x[i], j.dyn->needs())); });
}
BENCHMARK(BM_RhsContextNeeded);

// Everything (what every evaluation filled before models declared their needs).
void BM_RhsContextAll(benchmark::State& st) {
  Job& j = job();
  cycle(st, [&](std::size_t i) { benchmark::DoNotOptimize(j.dyn->context(j.t_s[i], j.x[i])); });
}
BENCHMARK(BM_RhsContextAll);

void BM_RhsSunTable(benchmark::State& st) {
  Job& j = job();
  const host::SunTable sun(j.sc.environment.sun_ephemeris, j.sc.t0_tt_s, j.sc.t0_tt_s + 86400.0);
  cycle(st, [&](std::size_t i) { benchmark::DoNotOptimize(sun.position_gcrf_m(j.sc.t0_tt_s + j.t_s[i])); });
}
BENCHMARK(BM_RhsSunTable);

void BM_RhsEarthRotation(benchmark::State& st) {
  Job& j = job();
  const host::EarthRotation earth(j.sc.environment.earth_rotation, j.sc.t0_tt_s, j.sc.tt_minus_utc_s,
                                  j.sc.t0_tt_s + j.sc.propagation.duration_s);
  cycle(st, [&](std::size_t i) { benchmark::DoNotOptimize(earth.rot_itrf_from_gcrf(j.sc.t0_tt_s + j.t_s[i])); });
}
BENCHMARK(BM_RhsEarthRotation);

void BM_RhsShadow(benchmark::State& st) {
  Job& j = job();
  cycle(st, [&](std::size_t i) {
    benchmark::DoNotOptimize(radiation::conical_shadow_sample(j.ctx[i].r_gcrf_m, j.ctx[i].r_sun_gcrf_m));
  });
}
BENCHMARK(BM_RhsShadow);

void BM_RhsAttitudeLaw(benchmark::State& st) {
  Job& j = job();
  std::vector<host::AttitudeInput> in;
  for (std::size_t i = 0; i < j.x.size(); ++i) in.push_back(j.dyn->attitude_input(j.t_s[i], j.x[i]));
  cycle(st, [&](std::size_t i) { benchmark::DoNotOptimize(j.models.law->rot_gcrf_from_body(in[i])); });
  st.SetLabel(j.models.law->name());
}
BENCHMARK(BM_RhsAttitudeLaw);

void BM_RhsModel(benchmark::State& st) {
  Job& j = job();
  const auto& f = j.models.forces.at(static_cast<std::size_t>(st.range(0)));
  st.SetLabel(f.model);
  cycle(st, [&](std::size_t i) { benchmark::DoNotOptimize(f.instance->acceleration_gcrf_mps2(j.ctx[i])); });
}
BENCHMARK(BM_RhsModel)->DenseRange(0, 2);

// A bare Boost.Odeint dopri5 two-body run of the default job: 10 days, rel 1e-12, abs 1e-9
// (per component, as sailprop's error checker), dense output read every 60 s.
void BM_TwoBodyDopri5Job(benchmark::State& st) {
  Job& j = job();
  namespace odeint = boost::numeric::odeint;
  using Dopri = odeint::runge_kutta_dopri5<State>;
  using Checker = odeint::default_error_checker<double, Dopri::algebra_type, Dopri::operations_type>;
  using Controlled = odeint::controlled_runge_kutta<Dopri, Checker>;
  const double mu = 398600.4415e9;
  long long evals = 0;
  auto sys = [&](const State& x, State& dxdt, double) {
    ++evals;
    const double r2 = x[0] * x[0] + x[1] * x[1] + x[2] * x[2];
    const double k = -mu / (r2 * std::sqrt(r2));
    dxdt = {x[3], x[4], x[5], k * x[0], k * x[1], k * x[2]};
  };
  const double t_end = j.sc.propagation.duration_s;
  for (auto _ : st) {
    evals = 0;
    odeint::dense_output_runge_kutta<Controlled> dense(
        Controlled(Checker(j.sc.propagation.abs_tol, j.sc.propagation.rel_tol, 1.0, 0.0)));
    dense.initialize(j.sc.orbit.state, 0.0, j.sc.propagation.initial_step_s);
    State out{};
    double next = 60.0;
    while (dense.current_time() < t_end) {
      dense.do_step(std::ref(sys));
      for (; next <= dense.current_time() && next <= t_end; next += 60.0) dense.calc_state(next, out);
    }
    benchmark::DoNotOptimize(out);
  }
  st.counters["evaluations"] = static_cast<double>(evals);
}
BENCHMARK(BM_TwoBodyDopri5Job)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
