// A plugin that references a symbol no library provides: dlopen(RTLD_NOW) must refuse it.
#include <sailforce/plugin.hpp>

extern "C" double sailforce_test_symbol_that_does_not_exist(double);

namespace {
class Unresolved final : public sailforce::ForceModel {
 public:
  Unresolved(const sailforce::ConfigView&, const sailforce::PluginContext&) {}
  Eigen::Vector3d acceleration_gcrf_mps2(const sailforce::EvalContext& ctx) const override {
    return Eigen::Vector3d::Constant(sailforce_test_symbol_that_does_not_exist(ctx.t_tt_s));
  }
};
}  // namespace

SAILFORCE_FORCE_PLUGIN("unresolved", "0.0.1", sailforce::model_entry<Unresolved>("test.unresolved"))
