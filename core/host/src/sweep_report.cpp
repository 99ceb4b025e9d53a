// The reports of a sweep, rebuilt from cases.jsonl against the grid: cases.csv (every case),
// errors.csv, band_<law>_<label>.csv, summary.json, the console table and the Fig. 3 plots.
#include "sweep_internal.hpp"

#include <sailforce/io/names.hpp>
#include <sailforce/io/process.hpp>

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

std::string band_file(const std::string& law, const std::string& label) { return "band_" + law + "_" + label + ".csv"; }

/// The paper's names of its models (Fig. 3 legend); other labels keep their own.
std::string legend_name(const std::string& label) {
  if (label == "none") return "PRP neglected";
  if (label == "ideal") return "ideal spherical";
  if (label == "optical") return "optical spherical (Eq. 18)";
  if (label == "gridded") return "gridded maps (reference)";
  return label;
}

/// A fixed colour (Okabe-Ito, colour-blind safe) and dash type per model: the paper's three
/// models always look the same, other labels take the remaining colours in order.
struct LineStyle {
  const char* color;
  int dash;
};
LineStyle style_for(const std::string& label, std::size_t other_index) {
  if (label == "optical") return {"#0072B2", 1};  // blue, solid
  if (label == "ideal") return {"#D55E00", 2};    // vermillion, dashed
  if (label == "none") return {"#009E73", 4};     // bluish green, dash-dot
  if (label == "gridded") return {"#000000", 1};
  // Yellow last: it is hard to see on white.
  constexpr LineStyle kOthers[] = {{"#E69F00", 1}, {"#56B4E9", 2}, {"#CC79A7", 3}, {"#000000", 4},
                                   {"#0072B2", 3}, {"#D55E00", 5}, {"#009E73", 3}, {"#F0E442", 5}};
  return kOthers[other_index % (sizeof kOthers / sizeof kOthers[0])];
}

/// The models in the paper's order (optical, ideal, none), then the others in the sweep's order.
std::vector<std::size_t> paper_model_order(const SweepSpec& spec) {
  std::vector<std::size_t> out;
  for (const char* label : {"optical", "ideal", "none"})
    for (std::size_t m = 0; m < spec.models.size(); ++m)
      if (spec.models[m].label == label) out.push_back(m);
  for (std::size_t m = 0; m < spec.models.size(); ++m)
    if (std::find(out.begin(), out.end(), m) == out.end()) out.push_back(m);
  return out;
}

/// The laws in the paper's order (orbit raising, inclination change), then the others.
std::vector<std::string> paper_law_order(const SweepSpec& spec) {
  std::vector<std::string> out;
  for (const char* law : {"orbit-raising", "inclination-change"})
    if (std::find(spec.laws.begin(), spec.laws.end(), law) != spec.laws.end()) out.push_back(law);
  for (const auto& law : spec.laws)
    if (std::find(out.begin(), out.end(), law) == out.end()) out.push_back(law);
  return out;
}

std::string plot_title(const SweepSpec& spec) { return spec.description.empty() ? spec.name : spec.description; }

/// The x range of the data: [min, max] LTAN, or ±0.5 h around a single one.
std::string xrange_of(const std::vector<double>& xs) {
  double lo = *std::min_element(xs.begin(), xs.end()), hi = *std::max_element(xs.begin(), xs.end());
  if (lo == hi) {
    lo -= 0.5;
    hi += 0.5;
  }
  return fmt::format("set xrange [{}:{}]\n", exact_decimal(lo), exact_decimal(hi));
}

/// Every string in the script is a gnuplot_string literal (in which gnuplot interprets nothing
/// but a doubled quote), titles are `noenhanced`; labels and laws are [A-Za-z0-9._-]+ anyway.
std::string plot_script(const SweepSpec& spec, const std::map<std::string, std::set<std::string>>& with_data) {
  using io::gnuplot_string;
  std::string gp;
  gp += "# ε_rel against LTAN: min-max band over the start dates, one panel per law (paper Fig. 3)\n";
  gp += "set datafile separator ','\n";
  gp += "set key outside right top noenhanced\nset grid\n" + xrange_of(spec.ltan_h) + "set xtics 3\n";
  gp += "set xlabel 'LTAN (h)'\nset ylabel 'relative error (%)'\n";
  std::string body;
  const std::vector<std::string> laws = paper_law_order(spec);
  // The sweep's title once over the panels; each panel names its law and the reference (short
  // enough for a panel beside its legend).
  body += fmt::format("set multiplot layout {},1 title {} noenhanced\n", laws.size(), gnuplot_string(plot_title(spec)));
  for (const auto& law : laws) {
    body += "set title " + gnuplot_string(law + " vs reference " + spec.reference) + " noenhanced\n";
    std::string plot;
    std::size_t others = 0;
    const auto it = with_data.find(law);
    for (std::size_t m : paper_model_order(spec)) {
      const std::string& label = spec.models[m].label;
      const bool paper_model = label == "optical" || label == "ideal" || label == "none" || label == "gridded";
      const LineStyle st = style_for(label, paper_model ? 0 : others++);
      if (label == spec.reference || it == with_data.end() || !it->second.count(label)) continue;
      const std::string file = gnuplot_string(band_file(law, label));
      const std::string col = gnuplot_string(st.color);
      const std::string name = legend_name(label);
      plot += fmt::format("{} using 1:2:3 with filledcurves fc rgb {} fs transparent solid 0.25 title {}, ", file, col,
                          gnuplot_string(name + ": min-max over start dates"));
      plot += fmt::format("{} using 1:4 with lines lc rgb {} dt {} lw 2 title {}, ", file, col, st.dash,
                          gnuplot_string(name + ": median"));
    }
    if (plot.empty())
      plot = "[0:24] [0:1] -1 notitle";  // nothing to compare in this law: an empty panel
    else
      plot.resize(plot.size() - 2);
    body += "plot " + plot + "\n";
  }
  body += "unset multiplot\n";
  const double height = 360.0 * laws.size();
  gp += fmt::format("set terminal svg size 1000,{} dynamic enhanced font 'Helvetica,12'\nset output 'fig3.svg'\n",
                    height);
  gp += body;
  gp += fmt::format("set terminal pngcairo size 1000,{} enhanced font 'Helvetica,11'\nset output 'fig3.png'\n", height);
  gp += body;
  gp += "set output\n";
  return gp;
}

/// Draws fig3.svg/png with gnuplot started without a shell (argument vector, cwd = DIR);
/// returns a note for the table, empty when it worked.
std::string draw_plots(const fs::path& dir, const std::string& script = "fig3.gp") {
  if (!io::find_program("gnuplot"))
    return "(gnuplot not installed: plots not drawn; " + script + " and its data are written)\n";
  io::remove_if_exists(dir / "gnuplot.log");
  const int rc = io::run_program({"gnuplot", script}, dir, dir / "gnuplot.log");
  if (rc != 0) return fmt::format("(gnuplot failed, exit status {}: see gnuplot.log)\n", rc);
  return {};
}

std::string fixed9(double v) { return fmt::format("{:.9f}", v); }

/// What every sweep summary.json starts with: the sweep, its case counts and the wall time.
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

/// The failed and missing cases under a table (at most ten listed).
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

std::string diff_file(const std::string& law, const std::string& label) { return "diff_" + law + "_" + label + ".csv"; }

struct Stats {
  std::size_t n = 0;
  double sum = 0, abs_sum = 0, lo = 0, hi = 0;
  void add(double v) {
    abs_sum += std::abs(v);
    lo = n ? std::min(lo, v) : v;
    hi = n ? std::max(hi, v) : v;
    sum += v;
    ++n;
  }
  double mean() const { return n ? sum / n : std::nan(""); }
  double mean_abs() const { return n ? abs_sum / n : std::nan(""); }
};

/// |mean| of the law's metric against altitude, log scale, one line per label, a panel per law.
std::string differences_script(const SweepSpec& spec, const std::map<std::string, std::set<std::string>>& with_data) {
  using io::gnuplot_string;
  const std::vector<std::string> laws = paper_law_order(spec);
  std::string body =
      fmt::format("set multiplot layout {},1 title {} noenhanced\n", laws.size(), gnuplot_string(plot_title(spec)));
  for (const auto& law : laws) {
    const bool inc = metric_for_law(law) == "inclination";
    body += "set title " + gnuplot_string(law + ": change against " + spec.reference) + " noenhanced\n";
    body += "set ylabel " + gnuplot_string(inc ? "mean |change in Δi| (mdeg)" : "mean |change in Δ(a−R)| (m)") + "\n";
    std::string plot;
    std::size_t k = 0;
    const auto it = with_data.find(law);
    for (const auto& m : spec.models) {
      if (m.label == spec.reference) continue;
      // The label set beside the others (PRP) in black, solid and thicker.
      const bool beside = m.label == spec.set_beside;
      const LineStyle st = beside ? LineStyle{"#000000", 1} : style_for("", k++);
      if (it == with_data.end() || !it->second.count(m.label)) continue;
      plot += fmt::format("{} using 1:2 with linespoints lc rgb {} dt {} lw {} pt {} title {}, ",
                          gnuplot_string(diff_file(law, m.label)), gnuplot_string(st.color), st.dash, beside ? 4 : 2,
                          beside ? 7 : 5 + k % 8, gnuplot_string(m.label));
    }
    if (plot.empty())
      plot = "[0:1] [1:10] -1 notitle";
    else
      plot.resize(plot.size() - 2);
    body += "plot " + plot + "\n";
  }
  body += "unset multiplot\n";
  std::string gp = "# Differences against the baseline label against altitude, one panel per law\n";
  gp += "set datafile separator ','\nset key outside right top noenhanced\nset grid\nset logscale y\n";
  gp += "set format y '10^{%T}'\nset xlabel 'altitude (km)'\n";
  if (!spec.altitude_km.empty()) gp += xrange_of(spec.altitude_km);
  const double height = 360.0 * laws.size();
  gp += fmt::format("set terminal svg size 900,{} dynamic enhanced font 'Helvetica,12'\nset output 'differences.svg'\n",
                    height);
  gp += body;
  gp += fmt::format("set terminal pngcairo size 900,{} enhanced font 'Helvetica,11'\nset output 'differences.png'\n",
                    height);
  gp += body;
  gp += "set output\n";
  return gp;
}

/// The differences report: for every (altitude, LTAN, date, law), each label's Δ(a − R) and Δi
/// minus the baseline's (spec.reference) in the same case; statistics grouped by altitude.
std::string write_differences(const SweepSpec& spec, const fs::path& dir, const CaseLog& log, const SweepCounts& counts,
                              double wall_time_s, const json& failed_list) {
  using io::csv_field;
  const std::size_t nl = spec.ltan_h.size(), ns = spec.start_utc.size(), nw = spec.laws.size();
  const std::size_t na = std::max<std::size_t>(1, spec.altitude_km.size());
  const auto at = [&](std::size_t m, std::size_t a, std::size_t w, std::size_t s, std::size_t l) -> const CaseResult* {
    const auto& r = log.results[(((m * na + a) * nw + w) * ns + s) * nl + l];
    return r && r->status == "completed" ? &*r : nullptr;
  };
  std::size_t ref = 0, beside = spec.models.size();
  for (std::size_t m = 0; m < spec.models.size(); ++m) {
    if (spec.models[m].label == spec.reference) ref = m;
    if (spec.models[m].label == spec.set_beside) beside = m;
  }
  const auto alt_text = [&](std::size_t a) {
    return spec.altitude_km.empty() ? std::string("base") : exact_decimal(spec.altitude_km[a]);
  };
  std::string csv =
      "altitude_km,ltan_h,start_utc,law,model,baseline_altitude_change_km,altitude_change_km,"
      "d_altitude_change_m,baseline_inclination_change_deg,inclination_change_deg,d_inclination_change_mdeg\n";
  // [alt][law][model]: differences of Δ(a − R) (m) and Δi (mdeg); and the baseline's own changes.
  std::vector<std::map<std::string, std::vector<Stats>>> dh(na), di(na);
  std::vector<std::map<std::string, Stats>> base_h(na), base_i(na);
  for (std::size_t a = 0; a < na; ++a)
    for (std::size_t w = 0; w < nw; ++w) {
      const std::string& law = spec.laws[w];
      dh[a][law].resize(spec.models.size());
      di[a][law].resize(spec.models.size());
      for (std::size_t s = 0; s < ns; ++s)
        for (std::size_t l = 0; l < nl; ++l) {
          const CaseResult* r0 = at(ref, a, w, s, l);
          if (!r0) continue;
          const double h0 = r0->final_altitude_km - r0->initial_altitude_km;
          const double i0 = r0->final_inclination_deg - r0->initial_inclination_deg;
          base_h[a][law].add(h0);
          base_i[a][law].add(1e3 * i0);
          for (std::size_t m = 0; m < spec.models.size(); ++m) {
            const CaseResult* rm = at(m, a, w, s, l);
            if (!rm || m == ref) continue;
            const double hm = rm->final_altitude_km - rm->initial_altitude_km;
            const double im = rm->final_inclination_deg - rm->initial_inclination_deg;
            dh[a][law][m].add(1e3 * (hm - h0));
            di[a][law][m].add(1e3 * (im - i0));
            csv += fmt::format("{},{},{},{},{},{},{},{:.6f},{:.9e},{:.9e},{:.6f}\n", alt_text(a),
                               exact_decimal(spec.ltan_h[l]), csv_field(spec.start_utc[s]), csv_field(law),
                               csv_field(spec.models[m].label), fixed9(h0), fixed9(hm), 1e3 * (hm - h0), i0, im,
                               1e3 * (im - i0));
          }
        }
    }
  io::write_file_atomic(dir / "differences.csv", csv);

  json summary = summary_head(spec, log, counts, wall_time_s, failed_list);
  summary["report"] = "differences";
  summary["baseline_model"] = spec.reference;
  const std::string beside_label = beside < spec.models.size() ? spec.models[beside].label : "";
  std::string table = fmt::format(
      "change of each label against {} in the same case (mean [min, max] over LTANs and dates){}:\n", spec.reference,
      beside_label.empty() ? ""
                           : "; x" + beside_label + ": mean |change| over mean |change| of " + beside_label +
                                 ", in Delta(a-R) for orbit raising, Delta-i for inclination change");
  table += fmt::format("{:>8} {:<20} {:<12} {:>4} {:>30} {:>30} {:>9}\n", "alt km", "law", "model", "n",
                       "d Delta(a-R) m", "d Delta-i mdeg", beside_label.empty() ? "" : ("x" + beside_label).c_str());
  std::map<std::string, std::map<std::string, std::vector<std::string>>> plot_rows;  // law → label → rows
  std::map<std::string, std::set<std::string>> with_data;
  for (std::size_t a = 0; a < na; ++a)
    for (const auto& law : paper_law_order(spec)) {
      const bool inc = metric_for_law(law) == "inclination";
      const Stats& bh = base_h[a][law];
      const Stats& bi = base_i[a][law];
      if (bh.n)
        table += fmt::format("{:>8} {:<20} {:<12} {:>4} {:>30} {:>30}\n", alt_text(a), law, spec.reference + " (own)",
                             bh.n, fmt::format("{:.1f} [{:.1f}, {:.1f}]", 1e3 * bh.mean(), 1e3 * bh.lo, 1e3 * bh.hi),
                             fmt::format("{:.3f} [{:.3f}, {:.3f}]", bi.mean(), bi.lo, bi.hi));
      json& js = summary["differences"][alt_text(a)][law];
      if (bh.n)
        js[spec.reference] = {
            {"n", bh.n}, {"altitude_change_m", 1e3 * bh.mean()}, {"inclination_change_mdeg", bi.mean()}};
      for (std::size_t m = 0; m < spec.models.size(); ++m) {
        if (m == ref) continue;
        const Stats& h = dh[a][law][m];
        const Stats& i = di[a][law][m];
        if (!h.n) continue;
        const std::string& label = spec.models[m].label;
        double ratio = std::nan("");
        if (beside < spec.models.size() && dh[a][law][beside].n) {
          // Mean magnitudes, not magnitudes of means: a change that flips sign with the LTAN
          // (the Sun and Moon on i) must not average away.
          const double num = inc ? i.mean_abs() : h.mean_abs();
          const double den = inc ? di[a][law][beside].mean_abs() : dh[a][law][beside].mean_abs();
          if (den != 0.0) ratio = num / den;
        }
        table += fmt::format("{:>8} {:<20} {:<12} {:>4} {:>30} {:>30} {:>9}\n", alt_text(a), law, label, h.n,
                             fmt::format("{:.2f} [{:.2f}, {:.2f}]", h.mean(), h.lo, h.hi),
                             fmt::format("{:.4f} [{:.4f}, {:.4f}]", i.mean(), i.lo, i.hi),
                             std::isnan(ratio) ? std::string() : fmt::format("{:.2f}", ratio));
        json jm = {{"n", h.n},
                   {"d_altitude_change_m", {{"mean", h.mean()}, {"min", h.lo}, {"max", h.hi}}},
                   {"d_inclination_change_mdeg", {{"mean", i.mean()}, {"min", i.lo}, {"max", i.hi}}}};
        if (!std::isnan(ratio)) jm["ratio_to_" + beside_label] = ratio;
        js[label] = jm;
        const double metric = inc ? i.mean_abs() : h.mean_abs();
        if (!spec.altitude_km.empty() && metric > 0)
          plot_rows[law][label].push_back(fmt::format("{},{:.9g}", exact_decimal(spec.altitude_km[a]), metric));
      }
    }
  for (const auto& [law, labels] : plot_rows)
    for (const auto& [label, rows] : labels) {
      std::string text = "altitude_km,mean_abs_change\n";
      for (const auto& r : rows) text += r + "\n";
      io::write_file_atomic(dir / diff_file(law, label), text);
      with_data[law].insert(label);
    }
  table += failed_note(counts, failed_list);
  summary["table"] = table;
  io::write_file_atomic(dir / "summary.json", summary.dump(2) + "\n");
  if (!spec.altitude_km.empty()) {
    io::write_file_atomic(dir / "differences.gp", differences_script(spec, with_data));
    if (!with_data.empty()) table += draw_plots(dir, "differences.gp");
  }
  return table;
}

}  // namespace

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

}  // namespace sailforce::host
