// The differences report of a sweep ([report] kind = "differences"): for every case, each
// label's Δ(a − R) and Δi minus the baseline's in the same case (differences.csv), their
// statistics by altitude and law (summary.json, the table) and the data of differences.gp.
#include "sweep_report_parts.hpp"

#include <sailforce/io/files.hpp>
#include <sailforce/io/names.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace sailforce::host::detail {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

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

}  // namespace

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

}  // namespace sailforce::host::detail
