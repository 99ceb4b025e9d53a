// A well-formed plugin whose model counts live instances, for lifetime tests.
#include <sailforce/plugin.hpp>

#include <atomic>

namespace {
std::atomic<int> g_live{0};

class Counter final : public sailforce::ForceModel {
 public:
  Counter(const sailforce::ConfigView&, const sailforce::PluginContext&) { ++g_live; }
  ~Counter() override { --g_live; }
  Eigen::Vector3d acceleration_gcrf_mps2(const sailforce::EvalContext&) const override {
    return Eigen::Vector3d(0.0, 0.0, static_cast<double>(g_live.load()));
  }
};
}  // namespace

SAILFORCE_FORCE_PLUGIN("test_counter", "0.0.1", sailforce::model_entry<Counter>("test.counter"))
