// Study sweeps (issue 17): labels adding lists of forces (and replacing a base model), the
// altitude axis with the sun-synchronous inclination, the differences report; and the Fig. 3
// style of issue 14 (legend names, fixed order, the paper column only when asked). Tiny sweeps.
#include <sailforce/host/sweep.hpp>

#include "sweep_test_support.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <map>
#include <string>

using namespace sailforce::test;
namespace host = sailforce::host;

namespace {

const std::string kStudyBase = std::string(SAILFORCE_SOURCE_DIR) + "/share/scenarios/acs3-study-base.toml";
const std::string kPaperBase = std::string(SAILFORCE_SOURCE_DIR) + "/share/scenarios/acs3-paper-base.toml";

fs::path write(const fs::path& f, const std::string& text) {
  std::ofstream(f) << text;
  return f;
}

std::string load_error(const fs::path& f) {
  try {
    (void)host::load_sweep(f);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(loaded)";
}

// Two labels with force lists (drag; a field replacing the point mass) and the baseline, two
// altitudes, one LTAN, one law, 0.05 days: 6 cases.
std::string study_text(const std::string& grid_extra = "", const std::string& report = "kind = \"differences\"\n") {
  return "name = \"study-tiny\"\ndescription = \"tiny study: changes against the paper's forces\"\n"
         "base_scenario = \"" +
         kStudyBase + "\"\nreference = \"paper\"\n[report]\n" + report +
         "[grid]\naltitude_km = [715, 1000]\nltan_h = [6.0]\nstart_utc = [\"2023-01-15T00:00:00\"]\n"
         "laws = [\"orbit-raising\"]\n" +
         grid_extra +
         "[models.paper]\n"
         "[[models.drag.forces]]\nmodel = \"drag\"\natmosphere = \"harris-priester\"\nsolar_activity = \"high\"\n"
         "[models.field]\nreplaces = [\"gravity\"]\n"
         "forces = [{ model = \"gravity\", field = \"ggm03s\", degree = 4 }]\n"
         "[propagation]\nduration_days = 0.05\nrel_tol = 1e-10\n";
}

}  // namespace

TEST(SweepStudy, SunSynchronousInclinationMatchesThePapersOrbit) {
  // The paper's 715 km orbit is sun-synchronous at 98.2490 deg (acs3-paper-base.toml).
  EXPECT_NEAR(host::sun_synchronous_inclination_deg(715.0), 98.2490, 2e-3);
  // Higher orbits need more inclination (cos i ∝ a^{7/2}).
  EXPECT_GT(host::sun_synchronous_inclination_deg(1500.0), host::sun_synchronous_inclination_deg(1000.0));
  EXPECT_THROW((void)host::sun_synchronous_inclination_deg(20000.0), std::exception);
}

TEST(SweepStudy, LabelsWithForceListsOverAltitudesGiveTheDifferencesReport) {
  const fs::path dir = fresh_dir("study");
  const fs::path f = write(dir / "study-tiny.toml", study_text());
  const host::SweepSpec spec = host::load_sweep(f);
  ASSERT_EQ(spec.models.size(), 3u);
  const auto cases = host::expand_cases(spec);
  ASSERT_EQ(cases.size(), 3u * 2u);
  EXPECT_EQ(cases.front().id, "alt=715|ltan=06|start=2023-01-15T00:00:00|law=orbit-raising|model=drag");

  const fs::path out = dir / "out";
  ASSERT_EQ(run({SAILPROP_EXE, "--log-level", "warn", "sweep", f.string(), "-o", out.string(), "--jobs", "2"},
                dir / "log.txt"),
            0)
      << read_text(dir / "log.txt");
  const std::string console = read_text(dir / "log.txt");
  EXPECT_NE(console.find("change of each label against paper"), std::string::npos) << console;

  // The altitude override took effect: a − R at the start is the grid's altitude, and the
  // inclination the sun-synchronous one of that altitude.
  const auto rows = read_csv(out / "cases.csv");
  ASSERT_EQ(rows.size(), 6u);
  std::map<std::string, std::map<std::string, double>> change;  // alt → label → Δ(a − R) km
  for (const auto& r : rows) {
    ASSERT_EQ(r.at("status"), "completed") << r.at("case_id") << ": " << r.at("message");
    const double h = std::stod(r.at("grid_altitude_km"));
    EXPECT_NEAR(std::stod(r.at("initial_altitude_km")), h, 1e-6) << r.at("case_id");
    EXPECT_NEAR(std::stod(r.at("initial_inclination_deg")), host::sun_synchronous_inclination_deg(h), 1e-6);
    change[r.at("grid_altitude_km")][r.at("model")] = std::stod(r.at("altitude_change_km"));
  }
  ASSERT_EQ(change.size(), 2u);

  // differences.csv: each label minus the baseline, in metres, per altitude.
  const auto diffs = read_csv(out / "differences.csv");
  ASSERT_EQ(diffs.size(), 2u * 2u);
  for (const auto& d : diffs) {
    const double expect =
        1e3 * (change.at(d.at("altitude_km")).at(d.at("model")) - change.at(d.at("altitude_km")).at("paper"));
    EXPECT_NEAR(std::stod(d.at("d_altitude_change_m")), expect, 1e-5) << d.at("altitude_km") << d.at("model");
  }
  nlohmann::json summary;
  std::ifstream(out / "summary.json") >> summary;
  EXPECT_EQ(summary["report"], "differences");
  const auto& s715 = summary["differences"]["715"]["orbit-raising"];
  const auto& s1000 = summary["differences"]["1000"]["orbit-raising"];
  // Drag (high activity) takes altitude, and much less at 1000 km than at 715 km.
  const double drag715 = s715["drag"]["d_altitude_change_m"]["mean"].get<double>();
  const double drag1000 = s1000["drag"]["d_altitude_change_m"]["mean"].get<double>();
  EXPECT_LT(drag715, 0.0);
  EXPECT_LT(std::abs(drag1000), 0.5 * std::abs(drag715));
  // The field changes the result: its J2 moves the osculating a by ±10 km over an orbit
  // (3/2 J2 R²/a), so up to ~20 km here; it replaced the point mass and was not summed with it
  // (a doubled GM would pull the sail down hundreds of kilometres in 72 minutes).
  const double field = s715["field"]["d_altitude_change_m"]["mean"].get<double>();
  EXPECT_GT(std::abs(field), 10.0);
  EXPECT_LT(std::abs(field), 3e4);
  // The plot script: title from the description, through gnuplot literals.
  const std::string gp = read_text(out / "differences.gp");
  EXPECT_NE(gp.find("title 'tiny study: changes against the paper''s forces' noenhanced"), std::string::npos) << gp;
  EXPECT_NE(gp.find("'orbit-raising: change against paper'"), std::string::npos) << gp;
  fs::remove_all(dir);
}

TEST(SweepStudy, BadLabelsAndAltitudesAreRefusedNamingFileLineAndKey) {
  const fs::path dir = fresh_dir("study_bad");
  const auto err = [&](const std::string& text) { return load_error(write(dir / "bad.toml", text)); };
  // Both forms in one label.
  {
    std::string t = study_text();
    t.replace(t.find("[models.paper]\n"), 15, "[models.paper]\nmodel = \"drag\"\nforces = [{ model = \"drag\" }]\n");
    const std::string e = err(t);
    EXPECT_NE(e.find("bad.toml"), std::string::npos) << e;
    EXPECT_NE(e.find("not both"), std::string::npos) << e;
  }
  // A model listed twice in one label.
  {
    std::string t = study_text();
    t.replace(t.find("[models.paper]\n"), 15,
              "[models.paper]\nforces = [{ model = \"drag\" }, { model = \"drag\", solar_activity = \"low\" }]\n");
    const std::string e = err(t);
    EXPECT_NE(e.find("bad.toml:"), std::string::npos) << e;
    EXPECT_NE(e.find("forces\"[1]"), std::string::npos) << e;
    EXPECT_NE(e.find("listed twice"), std::string::npos) << e;
  }
  // A model of the base added without `replaces`: summed twice.
  {
    std::string t = study_text();
    t.replace(t.find("replaces = [\"gravity\"]\n"), 23, "");
    const std::string e = err(t);
    EXPECT_NE(e.find("acs3-study-base.toml:"), std::string::npos) << e;
    EXPECT_NE(e.find("\"gravity\""), std::string::npos) << e;
    EXPECT_NE(e.find("twice"), std::string::npos) << e;
    EXPECT_NE(e.find("field"), std::string::npos) << e;  // the label
  }
  // `replaces` naming no model of the base.
  {
    std::string t = study_text();
    t.replace(t.find("replaces = [\"gravity\"]"), 22, "replaces = [\"gravity\", \"third-body\"]");
    EXPECT_NE(err(t).find("third-body"), std::string::npos);
  }
  // An altitude twice, a negative altitude, an altitude axis on a relative-error report.
  {
    std::string t = study_text();
    t.replace(t.find("[715, 1000]"), 11, "[715, 715.0]");
    const std::string e = err(t);
    EXPECT_NE(e.find("bad.toml:"), std::string::npos) << e;
    EXPECT_NE(e.find("\"altitude_km\"[1] = 715"), std::string::npos) << e;
  }
  {
    std::string t = study_text();
    t.replace(t.find("[715, 1000]"), 11, "[715, -3]");
    EXPECT_NE(err(t).find("\"altitude_km\"[1] = -3"), std::string::npos);
  }
  EXPECT_NE(err(study_text("", "kind = \"relative-error\"\n")).find("altitude_km"), std::string::npos);
  EXPECT_NE(err(study_text("", "kind = \"sums\"\n")).find("kind"), std::string::npos);
  // The single-model form and the old ids are unchanged without an altitude axis.
  const fs::path old = write(dir / "old.toml", "name = \"old\"\nbase_scenario = \"" + kPaperBase +
                                                   "\"\n[grid]\nltan_h = [6.0]\nstart_utc = [\"2023-01-15\"]\n"
                                                   "laws = [\"orbit-raising\"]\n[models.none]\n"
                                                   "[models.ideal]\nmodel = \"prp.spherical.ideal\"\n");
  const auto c = host::expand_cases(host::load_sweep(old));
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].id, "ltan=06|start=2023-01-15|law=orbit-raising|model=ideal");
  fs::remove_all(dir);
}

TEST(SweepFig3Style, LegendNamesFixedOrderAndPaperColumnOnlyWhenAsked) {
  const fs::path dir = fresh_dir("fig3style");
  // Laws and labels written out of the paper's order; the reference is a fourth label.
  const fs::path f =
      write(dir / "style.toml",
            "name = \"style\"\ndescription = \"Fig. 3 style check\"\nbase_scenario = \"" + kPaperBase +
                "\"\nreference = \"ref\"\n[grid]\nltan_h = [6.0, 12.0]\nstart_utc = [\"2023-01-15T00:00:00\"]\n"
                "laws = [\"inclination-change\", \"orbit-raising\"]\n"
                "[models.none]\n[models.ideal]\nmodel = \"prp.spherical.ideal\"\n"
                "[models.optical]\nmodel = \"prp.spherical.optical\"\n"
                "[models.ref]\nmodel = \"prp.spherical.optical\"\nflux = \"map-zonal\"\n"
                "[propagation]\nduration_days = 0.05\nrel_tol = 1e-9\n");
  const fs::path out = dir / "out";
  ASSERT_EQ(run({SAILPROP_EXE, "--log-level", "warn", "sweep", f.string(), "-o", out.string(), "--jobs", "2"},
                dir / "log.txt"),
            0)
      << read_text(dir / "log.txt");
  const std::string gp = read_text(out / "fig3.gp");
  for (const char* s : {"'PRP neglected: median'", "'ideal spherical: median'", "'optical spherical (Eq. 18): median'",
                        "'optical spherical (Eq. 18): min-max over start dates'",
                        "multiplot layout 2,1 title 'Fig. 3 style check'", "set title 'orbit-raising vs reference ref'",
                        "set xrange [6:12]", "lc rgb '#0072B2' dt 1", "lc rgb '#D55E00' dt 2", "lc rgb '#009E73' dt 4"})
    EXPECT_NE(gp.find(s), std::string::npos) << s << "\n" << gp;
  EXPECT_EQ(gp.find("style: orbit-raising"), std::string::npos);  // the title is the description
  EXPECT_LT(gp.find("orbit-raising vs"), gp.find("inclination-change vs"));
  EXPECT_LT(gp.find("'optical spherical (Eq. 18): median'"), gp.find("'ideal spherical: median'"));
  EXPECT_LT(gp.find("'ideal spherical: median'"), gp.find("'PRP neglected: median'"));

  // The console table: laws, then models, in the paper's order; no paper column.
  const std::string console = read_text(dir / "log.txt");
  EXPECT_EQ(console.find("paper (max)"), std::string::npos) << console;
  std::vector<std::size_t> at;
  for (const char* row : {"orbit-raising        optical", "orbit-raising        ideal", "orbit-raising        none",
                          "orbit-raising        ref", "inclination-change   optical", "inclination-change   none"}) {
    at.push_back(console.find(row));
    EXPECT_NE(at.back(), std::string::npos) << row << "\n" << console;
  }
  for (std::size_t i = 1; i < at.size(); ++i) EXPECT_LT(at[i - 1], at[i]) << i;
  // With [report] paper_figures the paper's maxima stand beside the table.
  host::SweepSpec spec = host::load_sweep(f);
  spec.paper_figures = true;
  const std::string table =
      host::write_sweep_reports(spec, out, host::read_case_log(out, host::expand_cases(spec)), {}, 0.0);
  EXPECT_NE(table.find("paper (max)"), std::string::npos) << table;
  EXPECT_NE(table.find("<= 12 %"), std::string::npos) << table;
  fs::remove_all(dir);
}
