#include <sailforce/host/run_plots.hpp>

#include <sailforce/constants.hpp>
#include <sailforce/io/files.hpp>
#include <sailforce/io/names.hpp>
#include <sailforce/io/process.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <iterator>
#include <map>
#include <string_view>

namespace sailforce::host {
namespace fs = std::filesystem;

namespace {

constexpr std::size_t kMaxCsvBytes = std::size_t{1} << 30;  // 1 GiB: a year at a 10 s step fits
constexpr std::size_t kMaxColumns = 4096;
constexpr std::size_t kMaxIntervals = 2000;  // shadow rectangles drawn of each kind (beyond: not shaded)
// |a| below this (a model switched off, e.g. SRP in the umbra) is left out of the log panel.
constexpr double kOffBelow_mps2 = 1e-15;

/// A CSV read as untrusted input: a header and rows of as many fields.
struct Csv {
  std::string name;  // file name, for messages
  std::vector<std::string> header;
  std::vector<std::vector<std::string_view>> rows;
  std::vector<std::size_t> lines;  // 1-based line of each row
  std::string text;                // owns the fields

  std::size_t column(const std::string& key) const {
    const auto it = std::find(header.begin(), header.end(), key);
    if (it == header.end()) throw PlotError(fmt::format("{}:1: no column \"{}\"", name, io::clip_for_message(key)));
    return static_cast<std::size_t>(it - header.begin());
  }
  bool has(const std::string& key) const { return std::find(header.begin(), header.end(), key) != header.end(); }
  double number(std::size_t row, std::size_t col) const {
    const std::string_view f = rows[row][col];
    double v = 0.0;
    const auto [p, ec] = std::from_chars(f.data(), f.data() + f.size(), v);
    if (ec != std::errc() || p != f.data() + f.size() || !std::isfinite(v))
      throw PlotError(fmt::format("{}:{}: {}: \"{}\" is not a finite number", name, lines[row],
                                  io::clip_for_message(header[col]), io::clip_for_message(f, 40)));
    return v;
  }
};

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t c = line.find(',', start);
    out.push_back(line.substr(start, c == std::string_view::npos ? std::string_view::npos : c - start));
    if (c == std::string_view::npos) break;
    if (out.size() > kMaxColumns) break;
    start = c + 1;
  }
  return out;
}

Csv read_csv(const fs::path& file) {
  Csv csv;
  csv.name = file.filename().string();
  try {
    csv.text = io::read_regular_file(file, kMaxCsvBytes, csv.name);
  } catch (const io::FileError& e) {
    throw PlotError(e.what());
  }
  std::string_view rest(csv.text);
  std::size_t line_no = 0;
  while (!rest.empty()) {
    const std::size_t nl = rest.find('\n');
    std::string_view line = rest.substr(0, nl);
    rest = nl == std::string_view::npos ? std::string_view() : rest.substr(nl + 1);
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.empty()) continue;
    std::vector<std::string_view> fields = split(line);
    if (fields.size() > kMaxColumns)
      throw PlotError(fmt::format("{}:{}: more than {} columns", csv.name, line_no, kMaxColumns));
    if (csv.header.empty()) {
      for (const auto f : fields) csv.header.emplace_back(f);
      continue;
    }
    if (fields.size() != csv.header.size())
      throw PlotError(
          fmt::format("{}:{}: {} fields, the header has {}", csv.name, line_no, fields.size(), csv.header.size()));
    csv.rows.push_back(std::move(fields));
    csv.lines.push_back(line_no);
  }
  if (csv.header.empty()) throw PlotError(csv.name + ": empty file (no header)");
  return csv;
}

struct Interval {
  double t0, t1;
};
struct Shadow {
  std::vector<Interval> penumbra, umbra;
};

// events.csv (epoch_utc,t_s,event): penumbra_entry … penumbra_exit and umbra_entry … umbra_exit;
// an exit before any entry starts at t_first, an entry without exit ends at t_last.
Shadow read_shadow(const fs::path& file, double t_first, double t_last) {
  Shadow s;
  const Csv csv = read_csv(file);
  const std::size_t ct = csv.column("t_s"), ce = csv.column("event");
  // NaN: not inside (no entry seen since the last exit).
  double pen = NAN, umb = NAN;
  for (std::size_t i = 0; i < csv.rows.size(); ++i) {
    const double t = csv.number(i, ct);
    const std::string_view ev = csv.rows[i][ce];
    if (ev == "penumbra_entry") {
      pen = t;
    } else if (ev == "penumbra_exit") {
      s.penumbra.push_back({std::isnan(pen) ? t_first : pen, t});
      pen = NAN;
    } else if (ev == "umbra_entry") {
      umb = t;
    } else if (ev == "umbra_exit") {
      s.umbra.push_back({std::isnan(umb) ? t_first : umb, t});
      umb = NAN;
    } else {
      throw PlotError(
          fmt::format("{}:{}: event: unknown \"{}\" (penumbra_entry, umbra_entry, umbra_exit, "
                      "penumbra_exit)",
                      csv.name, csv.lines[i], io::clip_for_message(ev, 40)));
    }
  }
  if (!std::isnan(pen)) s.penumbra.push_back({pen, t_last});
  if (!std::isnan(umb)) s.umbra.push_back({umb, t_last});
  return s;
}

std::string fmt_num(double v) { return std::isfinite(v) ? fmt::format("{:.12e}", v) : std::string("NaN"); }

// Okabe–Ito: distinguishable with the common colour-vision deficiencies, and in grey print
// with the dash types.
const char* const kColours[] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#000000"};

std::string line_style(std::size_t k) {
  return fmt::format("lc rgb {} dt {} lw 2", io::gnuplot_string(kColours[k % 7]), 1 + static_cast<int>(k % 5));
}

}  // namespace

const std::vector<std::string>& run_plot_files() {
  static const std::vector<std::string> files = {"run_elements.svg",
                                                 "run_elements.png",
                                                 "run_accelerations.svg",
                                                 "run_accelerations.png",
                                                 "plot_elements.dat",
                                                 "plot_accelerations.dat",
                                                 "plot.gp",
                                                 "gnuplot.log"};
  return files;
}

void require_gnuplot() {
  if (!io::find_program("gnuplot"))
    throw PlotError("gnuplot not found on PATH: the run plots need it (Debian/Ubuntu: apt install gnuplot-nox)");
}

std::vector<fs::path> write_run_plots(const fs::path& dir) {
  require_gnuplot();
  if (!fs::exists(dir / "trajectory.csv"))
    throw PlotError(fmt::format("{}: no trajectory.csv (a run with [output] csv = true writes it)",
                                io::clip_for_message(dir.string())));
  for (const std::string& f : run_plot_files()) io::remove_if_exists(dir / f);

  // Elements over time.
  const Csv traj = read_csv(dir / "trajectory.csv");
  if (traj.rows.empty()) throw PlotError("trajectory.csv: no rows");
  const std::size_t ct = traj.column("t_s"), ca = traj.column("a_km"), cecc = traj.column("e"),
                    ci = traj.column("i_deg");
  const double t_first = traj.number(0, ct), t_last = traj.number(traj.rows.size() - 1, ct);
  const bool days = t_last - t_first > 3 * 86400.0;
  const double t_unit = days ? 86400.0 : 3600.0;
  std::string dat;
  for (std::size_t i = 0; i < traj.rows.size(); ++i) {
    const double a = traj.number(i, ca);
    dat += fmt::format("{} {} {} {} {}\n", fmt_num(traj.number(i, ct) / t_unit), fmt_num(a),
                       fmt_num(traj.number(i, cecc)), fmt_num(traj.number(i, ci)), fmt_num(a - kEarthRadius_m / 1e3));
  }
  io::write_file_atomic(dir / "plot_elements.dat", dat);

  // Accelerations of each model, from dependent.csv.
  std::vector<std::string> models;
  if (fs::exists(dir / "dependent.csv")) {
    const Csv dep = read_csv(dir / "dependent.csv");
    const std::string suffix = ".a_r_mps2";
    for (const std::string& h : dep.header)
      if (h.size() > suffix.size() && h.compare(h.size() - suffix.size(), suffix.size(), suffix) == 0)
        models.push_back(h.substr(0, h.size() - suffix.size()));
    if (!models.empty() && !dep.rows.empty()) {
      const std::size_t dt = dep.column("t_s");
      std::vector<std::array<std::size_t, 6>> cols;
      for (const std::string& m : models)
        cols.push_back({dep.column(m + ".ax_gcrf_mps2"), dep.column(m + ".ay_gcrf_mps2"),
                        dep.column(m + ".az_gcrf_mps2"), dep.column(m + ".a_r_mps2"), dep.column(m + ".a_t_mps2"),
                        dep.column(m + ".a_n_mps2")});
      std::string acc;
      for (std::size_t i = 0; i < dep.rows.size(); ++i) {
        acc += fmt_num(dep.number(i, dt) / t_unit);
        for (const auto& c : cols) {
          const double ax = dep.number(i, c[0]), ay = dep.number(i, c[1]), az = dep.number(i, c[2]);
          const double norm = std::sqrt(ax * ax + ay * ay + az * az);
          fmt::format_to(std::back_inserter(acc), " {}",
                         fmt_num(norm > kOffBelow_mps2 ? norm : NAN));  // log axis: no zero
          for (int k = 3; k < 6; ++k) fmt::format_to(std::back_inserter(acc), " {}", fmt_num(dep.number(i, c[k])));
        }
        acc += '\n';
      }
      io::write_file_atomic(dir / "plot_accelerations.dat", acc);
    } else {
      models.clear();
    }
  }

  // Shadow from events.csv (written by runs with a shadow model; absent otherwise).
  std::string shade;
  if (fs::exists(dir / "events.csv")) {
    const Shadow s = read_shadow(dir / "events.csv", t_first, t_last);
    int k = 1;
    const auto add = [&](const std::vector<Interval>& v, const char* colour) {
      for (std::size_t i = 0; i < std::min(v.size(), kMaxIntervals); ++i)
        shade += fmt::format(
            "set object {} rect from {}, graph 0 to {}, graph 1 behind fc rgb {} fs solid 0.35 "
            "noborder\n",
            k++, fmt_num(v[i].t0 / t_unit), fmt_num(v[i].t1 / t_unit), io::gnuplot_string(colour));
    };
    add(s.penumbra, "#cccccc");
    add(s.umbra, "#999999");
  }

  using io::gnuplot_string;
  const std::string xlabel = gnuplot_string(days ? "time since start (days)" : "time since start (h)");
  const std::string shadow_note = shade.empty() ? "" : " (grey: Earth shadow, penumbra light, umbra dark)";
  std::string elements =
      "set multiplot layout 4,1 title " + gnuplot_string("osculating elements (GCRF)" + shadow_note) + "\n";
  const char* const panels[][2] = {{"2", "a (km)"}, {"3", "e"}, {"4", "i (deg)"}, {"5", "a - R (km)"}};
  for (const auto& p : panels)
    elements += fmt::format("set ylabel {}\nplot 'plot_elements.dat' using 1:{} with lines {} notitle\n",
                            gnuplot_string(p[1]), p[0], line_style(0));
  elements += "unset multiplot\n";

  std::string accel;
  if (!models.empty()) {
    // The central body's radial pull is ~1e4 times the others': RTN panels show the other models
    // (all of them when there is no other).
    std::vector<std::size_t> rtn_models;
    for (std::size_t m = 0; m < models.size(); ++m)
      if (models[m].rfind("gravity", 0) != 0) rtn_models.push_back(m);
    if (rtn_models.empty())
      for (std::size_t m = 0; m < models.size(); ++m) rtn_models.push_back(m);
    accel = "set multiplot layout 4,1 title " + gnuplot_string("accelerations of each model" + shadow_note) + "\n";
    accel += "set logscale y\nset format y '%.0e'\nset ylabel " + gnuplot_string("|a| (m/s^2)") + "\nplot ";
    for (std::size_t m = 0; m < models.size(); ++m)
      accel += fmt::format("{}'plot_accelerations.dat' using 1:{} with lines {} title {}", m ? ", " : "", 2 + 4 * m,
                           line_style(m), gnuplot_string(models[m]));
    accel += "\nunset logscale y\nset format y '%g'\n";
    const char* const comp[] = {"radial a_r (m/s^2)", "along-track a_t (m/s^2)", "cross-track a_n (m/s^2)"};
    for (int k = 0; k < 3; ++k) {
      accel += "set ylabel " + gnuplot_string(comp[k]) + "\nplot ";
      for (std::size_t j = 0; j < rtn_models.size(); ++j) {
        const std::size_t m = rtn_models[j];
        accel += fmt::format("{}'plot_accelerations.dat' using 1:{} with lines {} title {}", j ? ", " : "",
                             3 + 4 * m + k, line_style(m), gnuplot_string(models[m]));
      }
      accel += "\n";
    }
    accel += "unset multiplot\n";
  }

  std::string gp = "# Run plots written by sailprop plot; data: plot_*.dat in this folder.\n";
  gp += "set key outside right top noenhanced\nset grid\nset autoscale xfix\nset xlabel " + xlabel + "\n" + shade;
  std::vector<fs::path> written;
  const auto figure = [&](const std::string& stem, const std::string& body, int height) {
    gp += fmt::format("set terminal svg size 1000,{} dynamic noenhanced font 'Helvetica,12'\nset output {}\n", height,
                      gnuplot_string(stem + ".svg"));
    gp += body;
    gp += fmt::format("set terminal pngcairo size 1000,{} noenhanced font 'Helvetica,11'\nset output {}\n", height,
                      gnuplot_string(stem + ".png"));
    gp += body + "set output\n";
    written.push_back(dir / (stem + ".svg"));
    written.push_back(dir / (stem + ".png"));
  };
  figure("run_elements", elements, 1100);
  if (!accel.empty()) figure("run_accelerations", accel, 1100);
  io::write_file_atomic(dir / "plot.gp", gp);
  const int rc = io::run_program({"gnuplot", "plot.gp"}, dir, dir / "gnuplot.log");
  if (rc != 0)
    throw PlotError(
        fmt::format("gnuplot failed (exit status {}): see gnuplot.log in {}", rc, io::clip_for_message(dir.string())));
  for (const fs::path& f : written)
    if (!fs::is_regular_file(f) || fs::file_size(f) == 0)
      throw PlotError(fmt::format("gnuplot wrote no {} (see gnuplot.log)", f.filename().string()));
  return written;
}

}  // namespace sailforce::host
