#pragma once
/// \file
/// A scenario file (TOML), parsed and checked once. Keys and units: share/scenarios/README.md.

#include <sailforce/config.hpp>
#include <sailforce/host/environment.hpp>
#include <sailforce/host/propagator.hpp>
#include <sailforce/spacecraft.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace sailforce::host {

/// The frame of the elements given with an LTAN ([orbit] `ltan_frame`).
enum class LtanFrame {
  kGcrf,    ///< "gcrf": Ω = the mean Sun's right ascension of date + 15°/h (LTAN − 12 h), used as the GCRF node
  kOfDate,  ///< "of-date": i, Ω (and ω, f) in the mean equator and equinox of date, state rotated to GCRF
};

/// Keplerian elements as written (SI, radians) and the resulting state.
struct InitialOrbit {
  bool from_elements = true;
  double semi_major_axis_m = 0, eccentricity = 0, inclination_rad = 0, raan_rad = 0, arg_perigee_rad = 0,
         true_anomaly_rad = 0;
  bool raan_from_ltan = false;
  double ltan_h = 0;
  LtanFrame ltan_frame = LtanFrame::kGcrf;
  State state{};  ///< GCRF r [m], v [m/s]
};

struct Scenario {
  std::filesystem::path file;
  std::string name;         ///< `name` key, or the file stem: one path component (output folder)
  std::string object_name;  ///< [spacecraft] `name`, or `name`: one line, not empty (OEM OBJECT_NAME)
  std::string object_id;    ///< [spacecraft] `object_id` (default UNKNOWN): one line (OEM OBJECT_ID)
  ConfigNode root;          ///< owns the whole tree; every view below points into it
  std::string epoch_utc;    ///< as written
  double t0_tt_s = 0.0;     ///< TT seconds since J2000
  double tt_minus_utc_s = 0.0;
  InitialOrbit orbit;
  Spacecraft craft;  ///< [spacecraft], parsed and checked once (plugins get it in PluginContext::craft)
  EnvironmentSettings environment;
  PropagationSettings propagation;
  /// [output]: which files a run writes (`formats`, or the older `csv`/`oem` switches) and what
  /// it computes besides the trajectory. summary.json is always written.
  struct Output {
    bool csv = true, oem = true, events = true;  ///< trajectory.csv, trajectory.oem, events.csv
    bool dependent = false;         ///< compute the dependent variables (RunResult::dependent, host/dependent.hpp)
    bool write_dependent = true;    ///< ... and write them to dependent.csv (`formats` lists "dependent", or is absent)
    double dependent_step_s = 0.0;  ///< a multiple of propagation.output_step_s (0: that step)
    bool plots = false;             ///< draw the run plots (host/run_plots.hpp) at the end of the run
  } output;

  ConfigView root_view() const { return ConfigView(&root, ""); }
  ConfigView spacecraft() const;
  ConfigView attitude() const;
  /// The [[forces]] tables, with display paths `forces[i] (model)`.
  std::vector<ConfigView> forces() const;
  std::vector<std::string> force_model_names() const;
};

/// Reads and checks a scenario file: unknown, duplicated, missing, mistyped and out-of-range keys
/// are ConfigErrors naming the file, the line, the key and the value. Force-model and attitude
/// keys are checked later by the model and the law themselves.
Scenario load_scenario(const std::filesystem::path& file);
/// The output folder name (`name`, or the file stem) of a scenario file that may fail to load for
/// other reasons: nullopt if the file cannot be parsed or the name is not one path component.
/// Used to clear a stale summary after a failed validation.
std::optional<std::string> scenario_output_name(const std::filesystem::path& file) noexcept;
/// The same from an already-parsed tree (sweeps build scenarios in memory).
Scenario scenario_from_tree(ConfigNode root, const std::filesystem::path& file);

}  // namespace sailforce::host
