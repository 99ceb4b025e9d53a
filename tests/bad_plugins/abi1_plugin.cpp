// A plugin as the ABI-1 SDK built it: the descriptor of plugin ABI 1 (a model table, no law
// table) exported under sailforce_force_plugin_v1. The ABI-2 host must refuse it by its alias,
// before reading the struct, telling the user to rebuild it.
#include <sailforce/plugin.hpp>

namespace {

// The ABI-1 layout of plugin_abi.h, kept here as that SDK defined it.
struct abi1_model_entry {
  const char* name;
  sailforce_force_create_fn create;
};
struct abi1_plugin_info {
  uint32_t abi_version;
  uint32_t info_size;
  const char* build_id;
  const char* plugin_name;
  const char* plugin_version;
  const abi1_model_entry* models;
  uint32_t model_count;
};

class Null final : public sailforce::ForceModel {
 public:
  Null(const sailforce::ConfigView&, const sailforce::PluginContext&) {}
  Eigen::Vector3d acceleration_gcrf_mps2(const sailforce::EvalContext&) const override {
    return Eigen::Vector3d::Zero();
  }
};

const abi1_model_entry kModels[] = {{"test.abi1", &sailforce::create_model<Null>}};

}  // namespace

namespace abi1_plugin {
const abi1_plugin_info kInfo = {1,
                                sizeof(abi1_plugin_info),
                                "gcc-12|cxx11abi-1|eigen-3.4.0|align-16|spdlog-1.10|fmt-90100|api-1.2",
                                "abi1_plugin",
                                "0.0.1",
                                kModels,
                                1};
}

BOOST_DLL_ALIAS(abi1_plugin::kInfo, sailforce_force_plugin_v1)
