// Well-formed plugin whose models misbehave at run time, for the host's fault handling
// (tests/app/test_sailprop_faults.cpp, docs/hardening.md). Each model is harmless (zero
// acceleration) until its trigger, then faults on every later evaluation:
//   fault.throw_on_eval   throws; `exception` = "std" (std::runtime_error, default) or "int"
//                         (a non-std exception: the host must still name the model)
//   fault.nan             returns NaN in x
//   fault.inf_after       returns +Inf in z
//   fault.throw_in_factory  the factory throws a non-std exception (an int)
// Trigger keys (both optional; the model faults when either is reached, default: at once):
//   after_calls  = N      after N evaluations (counted per instance)
//   below_altitude_km = h when |r| − 6378.1363 km < h
#include <sailforce/plugin.hpp>

#include <atomic>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

namespace {
using namespace sailforce;

enum class Fault { kThrow, kNaN, kInf };

class FaultModel : public ForceModel {
 public:
  FaultModel(const ConfigView& cfg, Fault fault) : fault_(fault) {
    cfg.allow_only({"model", "after_calls", "below_altitude_km", "exception"});
    // With only below_altitude_km given, the call-count trigger is off.
    count_trigger_ = cfg.has("after_calls") || !cfg.has("below_altitude_km");
    after_calls_ = cfg.integer_or("after_calls", 0);
    cfg.require(after_calls_ >= 0, "after_calls", "must be >= 0");
    below_altitude_m_ = cfg.number_or("below_altitude_km", -1.0) * 1e3;
    if (fault == Fault::kThrow)
      non_std_ = cfg.choice("exception", {"std", "int"}, "std") == "int";
    else if (cfg.has("exception"))
      cfg.fail("exception", "only used by fault.throw_on_eval");
  }
  Eigen::Vector3d acceleration_gcrf_mps2(const EvalContext& ctx) const override {
    const std::int64_t n = calls_.fetch_add(1, std::memory_order_relaxed);
    const bool by_count = count_trigger_ && n >= after_calls_;
    const bool by_altitude = below_altitude_m_ >= 0.0 && ctx.r_gcrf_m.norm() - 6378136.3 < below_altitude_m_;
    if (!by_count && !by_altitude) return Eigen::Vector3d::Zero();
    switch (fault_) {
      case Fault::kThrow:
        if (non_std_) throw 42;
        throw std::runtime_error("deliberate fault in the acceleration (call " + std::to_string(n + 1) + ")");
      case Fault::kNaN:
        return {std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0};
      case Fault::kInf:
        return {0.0, 0.0, std::numeric_limits<double>::infinity()};
    }
    return Eigen::Vector3d::Zero();
  }

 private:
  Fault fault_;
  bool count_trigger_ = true;
  std::int64_t after_calls_ = 0;
  double below_altitude_m_ = -1.0;
  bool non_std_ = false;
  mutable std::atomic<std::int64_t> calls_{0};
};

struct ThrowOnEval final : FaultModel {
  ThrowOnEval(const ConfigView& c, const PluginContext&) : FaultModel(c, Fault::kThrow) {}
};
struct NaNModel final : FaultModel {
  NaNModel(const ConfigView& c, const PluginContext&) : FaultModel(c, Fault::kNaN) {}
};
struct InfAfter final : FaultModel {
  InfAfter(const ConfigView& c, const PluginContext&) : FaultModel(c, Fault::kInf) {}
};
struct ThrowInFactory final : ForceModel {
  ThrowInFactory(const ConfigView&, const PluginContext&) { throw 7; }
  Eigen::Vector3d acceleration_gcrf_mps2(const EvalContext&) const override { return Eigen::Vector3d::Zero(); }
};

}  // namespace

SAILFORCE_FORCE_PLUGIN("test_fault", "0.0.1", sailforce::model_entry<ThrowOnEval>("fault.throw_on_eval"),
                       sailforce::model_entry<NaNModel>("fault.nan"),
                       sailforce::model_entry<InfAfter>("fault.inf_after"),
                       sailforce::model_entry<ThrowInFactory>("fault.throw_in_factory"))
