#include <sailforce/host/attitude.hpp>
#include <sailforce/host/scenario.hpp>

namespace sailforce::host {

LawPtr create_attitude_law(const Scenario& sc, const PluginRegistry& registry,
                           const std::shared_ptr<spdlog::logger>& log,
                           const std::vector<std::filesystem::path>& data_dirs) {
  const ConfigView attitude = sc.attitude();
  const std::string law = attitude.text("law");
  LawContext ctx;
  ctx.logger = log ? log->clone(law) : nullptr;
  ctx.data_dirs = data_dirs;
  ctx.spacecraft = sc.spacecraft();
  ctx.model_name = law;
  ctx.scenario_dir = sc.file.parent_path();
  ctx.t0_tt_s = sc.t0_tt_s;
  ctx.duration_s = sc.propagation.duration_s;
  return registry.create_law(law, attitude, ctx);
}

}  // namespace sailforce::host
