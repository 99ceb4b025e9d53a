#pragma once
// Shared by the report sources of a sweep: sweep_report.cpp (cases.csv, errors.csv, the bands,
// summary.json and the table), sweep_differences.cpp (the differences report) and sweep_plots.cpp
// (the gnuplot scripts of both); not installed.
#include "sweep_internal.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace sailforce::host::detail {

/// The data files the plots read: a law's ε_rel band of one model, its differences of one label.
std::string band_file(const std::string& law, const std::string& label);
std::string diff_file(const std::string& law, const std::string& label);

/// The models in the paper's order (optical, ideal, none), then the others in the sweep's order.
std::vector<std::size_t> paper_model_order(const SweepSpec& spec);
/// The laws in the paper's order (orbit raising, inclination change), then the others.
std::vector<std::string> paper_law_order(const SweepSpec& spec);

/// fig3.gp: ε_rel bands against LTAN, a panel per law; `with_data`: law → labels with a band file.
std::string plot_script(const SweepSpec& spec, const std::map<std::string, std::set<std::string>>& with_data);
/// differences.gp: mean |change| against altitude, a panel per law; `with_data` as above.
std::string differences_script(const SweepSpec& spec, const std::map<std::string, std::set<std::string>>& with_data);
/// Runs gnuplot on `script` in `dir` without a shell; a note for the table, empty when it worked.
std::string draw_plots(const std::filesystem::path& dir, const std::string& script = "fig3.gp");

/// A length or an angle in the CSV files: nine decimals.
std::string fixed9(double v);
/// What every sweep summary.json starts with: the sweep, its case counts and the wall time.
nlohmann::json summary_head(const SweepSpec& spec, const CaseLog& log, const SweepCounts& counts, double wall_time_s,
                            const nlohmann::json& failed_list);
/// The failed and missing cases under a table (at most ten listed).
std::string failed_note(const SweepCounts& counts, const nlohmann::json& failed_list);

/// The differences report (differences.csv, diff_*.csv, summary.json, the plots); returns the table.
std::string write_differences(const SweepSpec& spec, const std::filesystem::path& dir, const CaseLog& log,
                              const SweepCounts& counts, double wall_time_s, const nlohmann::json& failed_list);

}  // namespace sailforce::host::detail
