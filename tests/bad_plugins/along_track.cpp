// A well-behaved test model with a known direction, for the dependent variables
// (tests/host/test_dependent.cpp): test.along_track returns a·v̂, `a_mps2` [m/s²] (default 1e-4),
// along the inertial velocity. It reads nothing but r and v.
#include <sailforce/plugin.hpp>

namespace {
using namespace sailforce;

class AlongTrack final : public ForceModel {
 public:
  AlongTrack(const ConfigView& cfg, const PluginContext&) {
    cfg.allow_only({"model", "a_mps2"});
    a_mps2_ = cfg.number_or("a_mps2", 1e-4);
  }
  Eigen::Vector3d acceleration_gcrf_mps2(const EvalContext& ctx) const override {
    return a_mps2_ * ctx.v_gcrf_mps.normalized();
  }
  EvalNeeds needs() const override { return EvalNeeds::kNone; }

 private:
  double a_mps2_ = 1e-4;
};

}  // namespace

SAILFORCE_FORCE_PLUGIN("test_along_track", "0.0.1", sailforce::model_entry<AlongTrack>("test.along_track"))
