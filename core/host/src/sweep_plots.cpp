// The gnuplot scripts of a sweep's reports and drawing them: fig3.gp (ε_rel bands against LTAN,
// the paper's Fig. 3) and differences.gp (changes against a baseline against altitude), with the
// paper's model names, fixed line styles and the paper's order of laws and models.
#include "sweep_report_parts.hpp"

#include <sailforce/io/files.hpp>
#include <sailforce/io/names.hpp>
#include <sailforce/io/process.hpp>

#include <fmt/format.h>

#include <algorithm>

namespace sailforce::host::detail {
namespace fs = std::filesystem;

namespace {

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

}  // namespace

std::string band_file(const std::string& law, const std::string& label) { return "band_" + law + "_" + label + ".csv"; }
std::string diff_file(const std::string& law, const std::string& label) { return "diff_" + law + "_" + label + ".csv"; }

std::vector<std::size_t> paper_model_order(const SweepSpec& spec) {
  std::vector<std::size_t> out;
  for (const char* label : {"optical", "ideal", "none"})
    for (std::size_t m = 0; m < spec.models.size(); ++m)
      if (spec.models[m].label == label) out.push_back(m);
  for (std::size_t m = 0; m < spec.models.size(); ++m)
    if (std::find(out.begin(), out.end(), m) == out.end()) out.push_back(m);
  return out;
}

std::vector<std::string> paper_law_order(const SweepSpec& spec) {
  std::vector<std::string> out;
  for (const char* law : {"orbit-raising", "inclination-change"})
    if (std::find(spec.laws.begin(), spec.laws.end(), law) != spec.laws.end()) out.push_back(law);
  for (const auto& law : spec.laws)
    if (std::find(out.begin(), out.end(), law) == out.end()) out.push_back(law);
  return out;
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

/// Draws fig3.svg/png with gnuplot started without a shell (argument vector, cwd = DIR);
/// returns a note for the table, empty when it worked.
std::string draw_plots(const fs::path& dir, const std::string& script) {
  if (!io::find_program("gnuplot"))
    return "(gnuplot not installed: plots not drawn; " + script + " and its data are written)\n";
  io::remove_if_exists(dir / "gnuplot.log");
  const int rc = io::run_program({"gnuplot", script}, dir, dir / "gnuplot.log");
  if (rc != 0) return fmt::format("(gnuplot failed, exit status {}: see gnuplot.log)\n", rc);
  return {};
}

}  // namespace sailforce::host::detail
