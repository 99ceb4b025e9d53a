// A plugin whose descriptor is deliberately wrong in one field, chosen at compile time:
//   BAD_ABI        abi_version = SAILFORCE_FORCE_PLUGIN_ABI + 1 (a newer plugin)
//   BAD_SIZE       info_size too large (a newer, longer descriptor)
//   BAD_BUILD_ID   another compiler and Eigen alignment (built with -mavx?)
//   BAD_NAME       a model name with upper case and a space
//   OLD_ALIAS      exported only under sailforce_force_plugin_v0 (an old plugin)
//   THROWING       a factory that throws
//   DUP_NAME       claims the model name "test.counter" already provided by good_counter
#include <sailforce/plugin.hpp>

#include <stdexcept>

namespace {
class Null final : public sailforce::ForceModel {
 public:
  Null(const sailforce::ConfigView&, const sailforce::PluginContext&) {
#ifdef THROWING
    throw std::runtime_error("deliberate failure in the factory");
#endif
  }
  Eigen::Vector3d acceleration_gcrf_mps2(const sailforce::EvalContext&) const override {
    return Eigen::Vector3d::Zero();
  }
};

#if defined(BAD_NAME)
constexpr const char* kModel = "Bad Name";
#elif defined(DUP_NAME)
constexpr const char* kModel = "test.counter";
#elif defined(THROWING)
constexpr const char* kModel = "test.throwing";
#else
constexpr const char* kModel = "test.null";
#endif

const sailforce_force_model_entry kModels[] = {sailforce::model_entry<Null>(kModel)};

#ifdef BAD_ABI
constexpr uint32_t kAbi = SAILFORCE_FORCE_PLUGIN_ABI + 1;
#else
constexpr uint32_t kAbi = SAILFORCE_FORCE_PLUGIN_ABI;
#endif
#ifdef BAD_SIZE
constexpr uint32_t kSize = sizeof(sailforce_force_plugin_info) + 8;
#else
constexpr uint32_t kSize = sizeof(sailforce_force_plugin_info);
#endif
#ifdef BAD_BUILD_ID
constexpr const char* kBuildId = "clang-99|cxx11abi-1|eigen-3.4.0|align-32|spdlog-1.10|fmt-90100|api-1";
#else
constexpr const char* kBuildId = SAILFORCE_BUILD_ID;
#endif
}  // namespace

namespace bad_plugin {
const sailforce_force_plugin_info kInfo = {kAbi, kSize, kBuildId, "bad_plugin", "0.0.1", kModels, 1, nullptr, 0};
}

#ifdef OLD_ALIAS
BOOST_DLL_ALIAS(bad_plugin::kInfo, sailforce_force_plugin_v0)
#else
BOOST_DLL_ALIAS(bad_plugin::kInfo, SAILFORCE_FORCE_PLUGIN_ALIAS)
#endif
