#include <sailforce/host/attitude.hpp>
#include <sailforce/host/scenario.hpp>

namespace sailforce::host {

PluginContext plugin_context_for(const Scenario& sc, const std::string& name,
                                 const std::shared_ptr<spdlog::logger>& log,
                                 const std::vector<std::filesystem::path>& data_dirs) {
  PluginContext ctx;
  ctx.logger = log ? log->clone(name) : nullptr;
  ctx.data_dirs = data_dirs;
  ctx.craft = sc.craft;
  ctx.spacecraft = sc.spacecraft();
  ctx.model_name = name;
  ctx.scenario_dir = sc.file.parent_path();
  return ctx;
}

LawPtr create_attitude_law(const Scenario& sc, const PluginRegistry& registry,
                           const std::shared_ptr<spdlog::logger>& log,
                           const std::vector<std::filesystem::path>& data_dirs) {
  const ConfigView attitude = sc.attitude();
  const std::string law = attitude.text("law");
  LawContext ctx;
  static_cast<PluginContext&>(ctx) = plugin_context_for(sc, law, log, data_dirs);
  ctx.t0_tt_s = sc.t0_tt_s;
  ctx.duration_s = sc.propagation.duration_s;
  return registry.create_law(law, attitude, ctx);
}

}  // namespace sailforce::host
