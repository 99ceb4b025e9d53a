// The reports of a sweep, rebuilt from cases.jsonl against the grid: cases.csv (every case),
// then either the relative-error report (errors.csv, band_<law>_<label>.csv, summary.json, the
// console table, the Fig. 3 plots) or the differences report (sweep_differences.cpp); the plots'
// scripts are in sweep_plots.cpp.
#include "sweep_report_parts.hpp"

#include <sailforce/io/names.hpp>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>
#include <tuple>

namespace sailforce::host {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

struct PaperFigure {
  const char* law;
  const char* model;
  const char* text;
};
// The paper's headline maxima of ε_rel (its §3, Fig. 3).
constexpr PaperFigure kPaper[] = {
    {"orbit-raising", "optical", "0.2-1.1 %"},    {"orbit-raising", "ideal", "<= 5 %"},
    {"orbit-raising", "none", "<= 12 %"},         {"inclination-change", "optical", "<= 3.4 %"},
    {"inclination-change", "ideal", "<= 19.2 %"}, {"inclination-change", "none", "<= 55 %"},
};

std::string paper_text(const std::string& law, const std::string& model) {
  for (const auto& p : kPaper)
    if (law == p.law && model == p.model) return p.text;
  return "-";
}

double quantity(const CaseResult& r, const std::string& metric, bool final_value) {
  if (metric == "inclination") return final_value ? r.final_inclination_deg : r.initial_inclination_deg;
  return final_value ? r.final_altitude_km : r.initial_altitude_km;
}

}  // namespace

namespace detail {

std::string fixed9(double v) { return fmt::format("{:.9f}", v); }

json summary_head(const SweepSpec& spec, const CaseLog& log, const SweepCounts& counts, double wall_time_s,
                  const json& failed_list) {
  json summary;
  summary["sweep"] = spec.name;
  summary["cases_total"] = counts.total;
  summary["cases_done"] = log.done;
  summary["cases_completed"] = counts.completed;
  summary["cases_failed"] = counts.failed;
  summary["cases_missing"] = counts.missing;
  summary["failed_cases"] = failed_list;
  summary["log_lines_ignored"] = log.foreign_lines;
  summary["wall_time_s"] = wall_time_s;
  return summary;
}

std::string failed_note(const SweepCounts& counts, const json& failed_list) {
  if (!counts.failed && !counts.missing) return {};
  std::string table =
      fmt::format("not in these statistics: {} failed and {} missing case(s) of {} (cases.csv lists them):\n",
                  counts.failed, counts.missing, counts.total);
  constexpr std::size_t kListed = 10;
  for (std::size_t k = 0; k < failed_list.size() && k < kListed; ++k)
    table += fmt::format("  {}: {}: {}\n", failed_list[k]["id"].get<std::string>(),
                         failed_list[k]["status"].get<std::string>(),
                         io::clip_for_message(failed_list[k]["message"].get<std::string>()));
  if (failed_list.size() > kListed) table += fmt::format("  ... and {} more\n", failed_list.size() - kListed);
  return table;
}

}  // namespace detail

using namespace detail;

std::string write_sweep_reports(const SweepSpec& spec, const fs::path& dir, const CaseLog& log,
                                const std::map<std::string, std::string>& errors, double wall_time_s,
                                SweepCounts* counts_out) {
  using io::csv_field;
  const std::vector<SweepCase> cases = expand_cases(spec);
  if (log.results.size() != cases.size()) throw std::logic_error("write_sweep_reports: log not read for this grid");
  // Index of a case: expand_cases() nests model, law, start date, LTAN (outermost first).
  // (A relative-error sweep has no altitude axis: load_sweep() refuses it.)
  const std::size_t nl = spec.ltan_h.size(), ns = spec.start_utc.size(), nw = spec.laws.size();
  const auto at = [&](std::size_t m, std::size_t w, std::size_t s, std::size_t l) -> const CaseResult* {
    const auto& r = log.results[((m * nw + w) * ns + s) * nl + l];
    return r && r->status == "completed" ? &*r : nullptr;
  };

  // cases.csv: every case of the grid, by LTAN, start date, law and model; failed and missing
  // ones with their status and message.
  SweepCounts counts;
  counts.total = cases.size();
  json failed_list = json::array();
  std::vector<std::size_t> order(cases.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const SweepCase &x = cases[a], &y = cases[b];
    return std::tie(x.altitude_km, x.ltan_h, x.start_utc, x.law, x.model) <
           std::tie(y.altitude_km, y.ltan_h, y.start_utc, y.law, y.model);
  });
  std::string csv =
      "case_id,ltan_h,start_utc,law,model,status,initial_altitude_km,final_altitude_km,altitude_change_km,"
      "initial_inclination_deg,final_inclination_deg,inclination_change_deg,steps,evaluations,message,run_time_s,"
      "grid_altitude_km\n";
  for (std::size_t i : order) {
    const SweepCase& c = cases[i];
    const auto& r = log.results[i];
    std::string status, message, numbers = ",,,,,,,", run_time;
    if (r) {
      status = r->status;
      message = r->message;
      numbers = fmt::format("{},{},{},{},{},{:.9e},{},{}", fixed9(r->initial_altitude_km), fixed9(r->final_altitude_km),
                            fixed9(r->final_altitude_km - r->initial_altitude_km), fixed9(r->initial_inclination_deg),
                            fixed9(r->final_inclination_deg), r->final_inclination_deg - r->initial_inclination_deg,
                            r->steps, r->evaluations);
      run_time = fmt::format("{:.3f}", r->run_time_s);
    } else if (const auto e = errors.find(c.id); e != errors.end()) {
      status = "error";
      message = e->second;
    } else {
      status = "missing";
      message = "no result in cases.jsonl (complete it with --resume)";
    }
    if (status == "completed")
      ++counts.completed;
    else if (status == "missing")
      ++counts.missing;
    else
      ++counts.failed;
    if (status != "completed") failed_list.push_back({{"id", c.id}, {"status", status}, {"message", message}});
    csv += fmt::format("{},{},{},{},{},{},{},{},{},{}\n", csv_field(c.id), exact_decimal(c.ltan_h),
                       csv_field(c.start_utc), csv_field(c.law), csv_field(c.model), csv_field(status), numbers,
                       csv_field(message), run_time, c.has_altitude ? exact_decimal(c.altitude_km) : "");
  }
  io::write_file_atomic(dir / "cases.csv", csv);
  if (spec.report == SweepReportKind::kDifferences) {
    std::string table = write_differences(spec, dir, log, counts, wall_time_s, failed_list);
    if (counts_out) *counts_out = counts;
    return table;
  }

  // errors.csv: every (LTAN, date, law) with a completed reference, every completed model.
  std::size_t ref = 0;
  for (std::size_t m = 0; m < spec.models.size(); ++m)
    if (spec.models[m].label == spec.reference) ref = m;
  std::string err = "ltan_h,start_utc,law,model,metric,initial,reference_final,model_final,eps_rel,eps_rel_percent\n";
  // law → model → LTAN → ε_rel [%] over the start dates
  std::map<std::string, std::map<std::string, std::map<double, std::vector<double>>>> eps;
  std::map<std::string, std::set<std::string>> with_data;
  for (std::size_t w = 0; w < nw; ++w) {
    const std::string& law = spec.laws[w];
    const std::string metric = metric_for_law(law);
    for (std::size_t s = 0; s < ns; ++s)
      for (std::size_t l = 0; l < nl; ++l) {
        const CaseResult* r0 = at(ref, w, s, l);
        if (!r0) continue;
        for (std::size_t m = 0; m < spec.models.size(); ++m) {
          const CaseResult* rm = at(m, w, s, l);
          if (!rm) continue;
          const double q0 = quantity(*r0, metric, false), qr = quantity(*r0, metric, true);
          const double qm = quantity(*rm, metric, true);
          const double e = relative_error(qr, qm, q0);
          const std::string& label = spec.models[m].label;
          err += fmt::format("{},{},{},{},{},{},{},{},{:.9e},{:.6f}\n", exact_decimal(spec.ltan_h[l]),
                             csv_field(spec.start_utc[s]), csv_field(law), csv_field(label), metric, fixed9(q0),
                             fixed9(qr), fixed9(qm), e, 100.0 * e);
          eps[law][label][spec.ltan_h[l]].push_back(100.0 * e);
          with_data[law].insert(label);
        }
      }
  }
  io::write_file_atomic(dir / "errors.csv", err);

  // Bands per LTAN (min, max, median over dates) for the plots, and the summary.
  json summary = summary_head(spec, log, counts, wall_time_s, failed_list);
  summary["reference_model"] = spec.reference;
  // The table in a fixed order: the paper's laws, then its models (optical, ideal, none), then
  // the others; the paper's maxima only for the paper's own grid ([report] paper_figures).
  std::string table =
      fmt::format("{:<20} {:<10} {:>12} {:>12} {:>12}", "law", "model", "min eps %", "median %", "max eps %");
  table += spec.paper_figures ? "   paper (max)\n" : "\n";
  for (const auto& law : paper_law_order(spec)) {
    for (std::size_t mi : paper_model_order(spec)) {
      const SweepModel& m = spec.models[mi];
      std::vector<double> all;
      std::string band = "ltan_h,min_percent,max_percent,median_percent\n";
      for (const auto& [l, v] : eps[law][m.label]) {
        const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
        all.insert(all.end(), v.begin(), v.end());
        band += fmt::format("{},{:.6f},{:.6f},{:.6f}\n", exact_decimal(l), *lo, *hi, median(v));
      }
      if (m.label != spec.reference) io::write_file_atomic(dir / band_file(law, m.label), band);
      std::sort(all.begin(), all.end());
      json jm;
      jm["n"] = all.size();
      if (!all.empty()) {
        jm["min_percent"] = all.front();
        jm["max_percent"] = all.back();
        jm["median_percent"] = median(all);
      }
      if (spec.paper_figures) jm["paper_max"] = paper_text(law, m.label);
      // Per-case cost of this model (completed cases).
      double t = 0;
      long long ev = 0;
      std::size_t n = 0;
      for (const auto& r : log.results)
        if (r && r->status == "completed" && r->c.law == law && r->c.model == m.label) {
          t += r->run_time_s;
          ev += r->evaluations;
          ++n;
        }
      if (n) {
        jm["mean_run_time_s"] = t / n;
        jm["mean_evaluations"] = static_cast<double>(ev) / n;
      }
      summary["errors"][law][m.label] = jm;
      if (!all.empty())
        table += fmt::format("{:<20} {:<10} {:>12.4f} {:>12.4f} {:>12.4f}{}\n", law, m.label, all.front(), median(all),
                             all.back(), spec.paper_figures ? "   " + paper_text(law, m.label) : "");
    }
  }
  table += failed_note(counts, failed_list);
  summary["table"] = table;
  io::write_file_atomic(dir / "summary.json", summary.dump(2) + "\n");
  io::write_file_atomic(dir / "fig3.gp", plot_script(spec, with_data));
  if (with_data.empty())
    table += "(no completed case with a completed reference: plots not drawn)\n";
  else
    table += draw_plots(dir);
  if (counts_out) *counts_out = counts;
  return table;
}

int finish_sweep(const SweepSpec& spec, const fs::path& dir, const SweepOutcome& o, std::FILE* out) {
  const CaseLog log = read_case_log(dir, expand_cases(spec));
  std::fprintf(out, "%s: %zu of %zu cases done (%zu before, %zu now, %zu failed) in %.1f s\n", spec.name.c_str(),
               log.done, o.total, o.done_before, o.done_now, o.failed, o.wall_time_s);
  if (log.foreign_lines)
    std::fprintf(out, "warning: %zu line(s) of %s name cases not in this sweep's grid: ignored\n", log.foreign_lines,
                 (dir / "cases.jsonl").string().c_str());
  if (log.duplicate_lines)
    std::fprintf(out, "warning: %zu case(s) appear more than once in %s: the last line of each counts\n",
                 log.duplicate_lines, (dir / "cases.jsonl").string().c_str());
  if (o.interrupted) {
    std::fprintf(out, "interrupted: finished cases are saved; complete with --resume\n");
    return 130;
  }
  SweepCounts counts;
  const std::string table = write_sweep_reports(spec, dir, log, o.errors, o.wall_time_s, &counts);
  if (spec.report == SweepReportKind::kDifferences) {
    std::fprintf(out, "\n%s", table.c_str());
    std::fprintf(out, "wrote %s/{cases.csv,differences.csv,summary.json%s}\n", dir.string().c_str(),
                 spec.altitude_km.empty() ? "" : ",differences.svg,differences.png");
  } else {
    std::fprintf(out, "\nrelative error of each model against %s (Eq. 32), over all LTANs and dates:\n%s",
                 spec.reference.c_str(), table.c_str());
    std::fprintf(out, "wrote %s/{cases.csv,errors.csv,summary.json,fig3.svg,fig3.png}\n", dir.string().c_str());
  }
  std::fprintf(out, "%zu of %zu cases completed, %zu failed, %zu missing\n", counts.completed, counts.total,
               counts.failed, counts.missing);
  return counts.failed == 0 && counts.missing == 0 ? 0 : 3;
}

json sweep_outcome_json(const SweepSpec& spec, const SweepOutcome& o) {
  return {{"name", spec.name},
          {"reference", spec.reference},
          {"total", o.total},
          {"done_before", o.done_before},
          {"done_now", o.done_now},
          {"failed", o.failed},
          {"interrupted", o.interrupted},
          {"wall_time_s", o.wall_time_s}};
}

}  // namespace sailforce::host
