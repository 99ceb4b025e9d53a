// The `prp.gridded` plugin through the real host: loaded by the PluginRegistry from the build
// tree, created from a configuration tree with the shipped maps, evaluated; its settings wiring
// against Eq. 18 (uniform user maps written to a temp dir); diagnostics; and the configuration
// errors the plugin adds on top of the map loader (tests/earth/test_maps.cpp covers the loader):
// every message names the key and, for file problems, the file.

#include <sailforce/constants.hpp>
#include <sailforce/earth/maps.hpp>
#include <sailforce/host/registry.hpp>
#include <sailforce/radiation/optics.hpp>
#include <sailforce/radiation/spherical_prp.hpp>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <string>

#ifndef SAILFORCE_TEST_PLUGIN_DIR
#error "SAILFORCE_TEST_PLUGIN_DIR must name the directory of the built prp_gridded plugin"
#endif

namespace {

using namespace sailforce;
namespace fs = std::filesystem;
using Eigen::Vector3d;

class MapSink final : public DiagnosticSink {
 public:
  void scalar(std::string_view k, double v) override { scalars[std::string(k)] = v; }
  void vector(std::string_view k, const Eigen::Vector3d& v) override { vectors[std::string(k)] = v; }
  void text(std::string_view k, std::string_view v) override { texts[std::string(k)] = std::string(v); }
  std::map<std::string, double> scalars;
  std::map<std::string, Eigen::Vector3d> vectors;
  std::map<std::string, std::string> texts;
};

class PrpGriddedPlugin : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    registry_ = std::make_unique<host::PluginRegistry>();
    registry_->load(host::SearchPath{{}, {fs::path(SAILFORCE_TEST_PLUGIN_DIR)}});
  }
  static void TearDownTestSuite() { registry_.reset(); }

  void SetUp() override {
    ASSERT_TRUE(registry_->has_model("prp.gridded")) << "not found in " << SAILFORCE_TEST_PLUGIN_DIR;
    spacecraft_ = ConfigNode::table();
    spacecraft_.set("characteristic_acceleration_mm_s2", ConfigNode::number(0.045));
    spacecraft_.set("optics", ConfigNode::string("acs3"));
    dir_ = fs::temp_directory_path() /
           ("sailforce_prp_gridded_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  PluginContext context() const {
    PluginContext ctx;
    ctx.model_name = "prp.gridded";
    ctx.data_dirs = {fs::path(SAILFORCE_SOURCE_DIR) / "share"};
    ctx.scenario_dir = dir_;
    ctx.spacecraft = ConfigView(&spacecraft_, "spacecraft");
    ctx.craft = sailforce::radiation::parse_spacecraft(ctx.spacecraft);  // as the host does
    return ctx;
  }
  static ConfigNode table() {
    ConfigNode cfg = ConfigNode::table();
    cfg.set("model", ConfigNode::string("prp.gridded"));
    return cfg;
  }
  host::ModelPtr create(const ConfigNode& cfg) const {
    return registry_->create("prp.gridded", ConfigView(&cfg, "forces[3] (prp.gridded)"), context());
  }
  // The message of the ConfigError that creating `cfg` throws ("" if none).
  std::string error_of(const ConfigNode& cfg) const {
    try {
      create(cfg);
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "";
  }
  static EvalContext eval_context(const Vector3d& r, const Vector3d& n) {
    EvalContext ctx;
    ctx.t_utc_s = 727012800.0;  // 2023-01-15T00:00 UTC
    ctx.r_gcrf_m = r;
    ctx.rot_gcrf_from_body.col(2) = n;
    ctx.rot_gcrf_from_body.col(0) = n.unitOrthogonal();
    ctx.rot_gcrf_from_body.col(1) = n.cross(n.unitOrthogonal());
    ctx.r_sun_gcrf_m = 1.47e11 * Vector3d(0.3, 0.9, 0.3).normalized();
    return ctx;
  }

  static std::unique_ptr<host::PluginRegistry> registry_;
  ConfigNode spacecraft_;
  fs::path dir_;
};
std::unique_ptr<host::PluginRegistry> PrpGriddedPlugin::registry_;

// (f) Defaults (shipped CERES maps): finite, non-zero, of PRP size, diagnostics consistent.
TEST_F(PrpGriddedPlugin, DefaultsEvaluateFiniteValuesWithDiagnostics) {
  const host::ModelPtr m = create(table());
  const Vector3d r = (kEarthRadius_m + 715e3) * Vector3d(0.2, 0.9, 0.4).normalized();
  for (const Vector3d& n : {Vector3d(r.normalized()), Vector3d(0.0, 0.0, 1.0), Vector3d(-0.6, 0.0, -0.8)}) {
    const EvalContext ctx = eval_context(r, n);
    const Vector3d a = m->acceleration_gcrf_mps2(ctx);
    EXPECT_TRUE(a.allFinite());
    EXPECT_GT(a.norm(), 1e-8);  // ≈ 0.1–0.4 of a_c at 715 km
    EXPECT_LT(a.norm(), 4.5e-5);
    EXPECT_EQ(m->acceleration_gcrf_mps2(ctx), a);  // same context, same result
    MapSink d;
    m->diagnostics(ctx, d);
    for (const char* k : {"elements", "pca_rad", "view_angle_rad", "irradiance_albedo_wpm2", "irradiance_infrared_wpm2",
                          "flux_total_wpm2", "a_normal_mps2", "a_transversal_mps2"})
      EXPECT_TRUE(d.scalars.count(k)) << k;
    EXPECT_GT(d.scalars["elements"], 100);
    EXPECT_NEAR(d.scalars["view_angle_rad"], std::asin(kEarthRadius_m / r.norm()), 1e-12);
    EXPECT_GT(d.scalars["irradiance_infrared_wpm2"], 100.0);  // OLR ≈ 240 W/m² × H² ≈ 0.81
    EXPECT_NEAR(std::hypot(d.scalars["a_normal_mps2"], d.scalars["a_transversal_mps2"]), a.norm(), 1e-12 * a.norm());
  }
}

// Settings wiring (a_c, optics, map keys, albedo switch) against Eq. 18: a uniform OLR map written
// to the scenario directory, albedo off.
TEST_F(PrpGriddedPlugin, UniformUserMapMatchesEq18) {
  const earth::EarthMap olr(earth::global_grid_header("olr", "W/m^2", 18, 36, 12),
                            std::vector<double>(18 * 36 * 12, 250.0));
  olr.save((dir_ / "flat_olr.sfmap.gz").string());
  ConfigNode cfg = table();
  cfg.set("olr_map", ConfigNode::string("flat_olr.sfmap.gz"));
  cfg.set("albedo", ConfigNode::boolean(false));
  const host::ModelPtr m = create(cfg);
  const Vector3d r = (kEarthRadius_m + 715e3) * Vector3d(0.5, -0.1, 0.8).normalized();
  const auto sail = radiation::optical_preset("acs3");
  for (const Vector3d& n :
       {Vector3d(0.1, 0.2, 0.97).normalized(), Vector3d(1.0, 0.0, 0.0), Vector3d(-0.3, 0.9, -0.2).normalized()}) {
    const Vector3d a = m->acceleration_gcrf_mps2(eval_context(r, n));
    const Vector3d b = radiation::spherical_prp(r, n, sail, 250.0, 4.5e-5).acceleration_mps2;
    EXPECT_LT((a - b).norm() / b.norm(), 1e-6);
  }
}

// (e) Errors the plugin adds: each names the key; file problems also name the file.
TEST_F(PrpGriddedPlugin, ConfigurationErrorsNameKeyAndFile) {
  {
    ConfigNode cfg = table();
    cfg.set("olr_map", ConfigNode::string("no_such_map.sfmap.gz"));
    const std::string e = error_of(cfg);
    EXPECT_NE(e.find("olr_map"), std::string::npos) << e;
    EXPECT_NE(e.find("no_such_map.sfmap.gz"), std::string::npos) << e;
  }
  {  // truncated gzip stream
    const earth::EarthMap alb(earth::global_grid_header("albedo", "1", 18, 36, 1), std::vector<double>(18 * 36, 0.3));
    const fs::path good = dir_ / "good_albedo.sfmap.gz", bad = dir_ / "truncated_albedo.sfmap.gz";
    alb.save(good.string());
    std::ifstream in(good, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::ofstream(bad, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
    ConfigNode cfg = table();
    cfg.set("albedo_map", ConfigNode::string(bad.filename().string()));
    const std::string e = error_of(cfg);
    EXPECT_NE(e.find("albedo_map"), std::string::npos) << e;
    EXPECT_NE(e.find("truncated_albedo.sfmap.gz"), std::string::npos) << e;
  }
  {  // an albedo map given as the OLR map
    ConfigNode cfg = table();
    cfg.set("olr_map", ConfigNode::string(earth::kShippedAlbedoMap));
    const std::string e = error_of(cfg);
    EXPECT_NE(e.find("olr_map"), std::string::npos) << e;
    EXPECT_NE(e.find("albedo"), std::string::npos) << e;
  }
  for (const auto& [key, node] : {std::pair<const char*, ConfigNode>{"n_beta", ConfigNode::integer(0)},
                                  {"n_psi", ConfigNode::integer(100000)},
                                  {"map_spatial_interpolation", ConfigNode::string("bicubic")},
                                  {"map_time_interpolation", ConfigNode::string("spline")},
                                  {"albedo", ConfigNode::string("yes")}}) {
    ConfigNode cfg = table();
    cfg.set(key, node);
    const std::string e = error_of(cfg);
    EXPECT_NE(e.find(key), std::string::npos) << key << ": " << e;
  }
  {  // unknown key, with the nearest spelling
    ConfigNode cfg = table();
    cfg.set("n_bta", ConfigNode::integer(16));
    const std::string e = error_of(cfg);
    EXPECT_NE(e.find("n_bta"), std::string::npos) << e;
    EXPECT_NE(e.find("n_beta"), std::string::npos) << e;
  }
}

}  // namespace
