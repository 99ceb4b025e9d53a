// Numerical robustness of every shipped force model, loaded by name through the registry like
// sailprop does (docs/hardening.md): a dense grid of geometries including the degenerate ones
// (sail edge-on to the Earth, normal along ±r̂ and ±ŝ, Sun behind the Earth, umbra and penumbra
// boundaries, the α⊕ + φ = π/2 case boundary of the spherical PRP hit exactly, altitudes
// 150 km … 100 000 km) must give finite accelerations, and the PRP must not jump across the case
// boundary or across edge-on (where the in and out faces swap) by more than the grid step allows.
// prp.gridded is included when its plugin is built (plugins/prp_gridded), skipped otherwise.
#include <sailforce/astro/earth_rotation.hpp>
#include <sailforce/constants.hpp>
#include <sailforce/host/registry.hpp>
#include <sailforce/radiation/optics.hpp>
#include <sailforce/radiation/shadow.hpp>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cctype>
#include <cmath>
#include <filesystem>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#ifndef SAILFORCE_TEST_PLUGIN_DIR
#error "SAILFORCE_TEST_PLUGIN_DIR must name the directory of the built plugins"
#endif

namespace {
namespace fs = std::filesystem;
using namespace sailforce;
using host::ModelPtr;
using host::PluginRegistry;

constexpr double kPi = 3.14159265358979323846;
constexpr double kR = kEarthRadius_m;
constexpr double kAu = 1.495978707e11;
// 2023-03-20T00:00:00 TT, near the equinox: TT seconds since J2000.
constexpr double kT = 732542400.0;

PluginRegistry& registry() {
  static PluginRegistry reg;
  static bool loaded = false;
  if (!loaded) {
    reg.load(host::SearchPath{{}, {fs::path(SAILFORCE_TEST_PLUGIN_DIR)}});
    loaded = true;
  }
  return reg;
}

// One model configuration to test: [[forces]] keys and the [spacecraft] optics.
struct ModelCase {
  std::string label, model;
  std::vector<std::pair<std::string, std::string>> keys;  // string-valued extra keys
  std::string optics = "acs3";
  bool prp = false;  // spherical/gridded PRP: checked for continuity
  std::vector<std::pair<std::string, long long>> int_keys = {};
};

struct Built {
  ModelCase c;
  ConfigNode cfg, spacecraft;
  ModelPtr model;
};

std::unique_ptr<Built> build(const ModelCase& c) {
  auto b = std::make_unique<Built>();
  b->c = c;
  b->cfg = ConfigNode::table();
  b->cfg.set("model", ConfigNode::string(c.model));
  for (const auto& [k, v] : c.keys) b->cfg.set(k, ConfigNode::string(v));
  for (const auto& [k, v] : c.int_keys) b->cfg.set(k, ConfigNode::integer(v));
  b->spacecraft = ConfigNode::table();
  b->spacecraft.set("optics", ConfigNode::string(c.optics));
  b->spacecraft.set("characteristic_acceleration_mm_s2", ConfigNode::number(0.045));
  PluginContext ctx;
  ctx.spacecraft = ConfigView(&b->spacecraft, "spacecraft");
  ctx.craft = radiation::parse_spacecraft(ctx.spacecraft);  // as the host does
  ctx.model_name = c.model;
  ctx.data_dirs = {fs::path(SAILFORCE_SOURCE_DIR) / "share"};
  b->model = registry().create(c.model, ConfigView(&b->cfg, "forces[0] (" + c.model + ")"), ctx);
  return b;
}

// Evaluation context for position r, sail normal n, Sun at r_sun (as the host fills it).
EvalContext context(const Eigen::Vector3d& r, const Eigen::Vector3d& n, const Eigen::Vector3d& r_sun) {
  EvalContext ctx;
  ctx.t_tt_s = kT;
  ctx.t_utc_s = kT - 69.184;
  ctx.r_gcrf_m = r;
  ctx.v_gcrf_mps = r.cross(Eigen::Vector3d::UnitZ()).normalized() * std::sqrt(kEarthMu_m3ps2 / r.norm());
  if (!ctx.v_gcrf_mps.allFinite()) ctx.v_gcrf_mps = {0.0, std::sqrt(kEarthMu_m3ps2 / r.norm()), 0.0};
  ctx.r_sun_gcrf_m = r_sun;
  ctx.rot_itrf_from_gcrf = astro::rot_itrf_from_gcrf(kT);
  ctx.sun_fraction = radiation::fractional_shadow_factor(r, r_sun);
  ctx.sunlit = radiation::shadow_event_function(r, r_sun) > 0.0;
  // Body axes: z = n̂, x any unit vector ⟂ n̂.
  const Eigen::Vector3d nz = n.normalized();
  Eigen::Vector3d x = nz.unitOrthogonal();
  ctx.rot_gcrf_from_body.col(0) = x;
  ctx.rot_gcrf_from_body.col(1) = nz.cross(x);
  ctx.rot_gcrf_from_body.col(2) = nz;
  return ctx;
}

std::string describe(const EvalContext& ctx) {
  std::ostringstream os;
  os.precision(17);
  os << "r = [" << ctx.r_gcrf_m.transpose() << "] m (alt " << (ctx.r_gcrf_m.norm() - kR) / 1e3 << " km), n = ["
     << ctx.n_hat_gcrf().transpose() << "], r_sun = [" << ctx.r_sun_gcrf_m.transpose()
     << "], nu = " << ctx.sun_fraction;
  return os.str();
}

const std::vector<double> kAltitudesKm = {150,  151,  200,   300,   500,   715,   1000,
                                          2000, 5000, 10000, 20000, 35786, 50000, 100000};

// Unit directions: ±axes, the 8 cube diagonals, and a deterministic spread (Fibonacci sphere).
std::vector<Eigen::Vector3d> directions(int spread) {
  std::vector<Eigen::Vector3d> d = {Eigen::Vector3d::UnitX(),  -Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
                                    -Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(),  -Eigen::Vector3d::UnitZ()};
  for (int sx : {-1, 1})
    for (int sy : {-1, 1})
      for (int sz : {-1, 1}) d.push_back(Eigen::Vector3d(sx, sy, sz).normalized());
  const double golden = kPi * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < spread; ++i) {
    const double z = 1.0 - 2.0 * (i + 0.5) / spread, rho = std::sqrt(1.0 - z * z);
    d.emplace_back(rho * std::cos(golden * i), rho * std::sin(golden * i), z);
  }
  return d;
}

// Sail normals for a position: ±r̂, ±ŝ, edge-on (two, ⟂ r̂), the exact case boundary
// α⊕ = π/2 − φ (n̂·r̂ = H) on both faces, and a few tilts.
std::vector<Eigen::Vector3d> normals(const Eigen::Vector3d& r, const Eigen::Vector3d& r_sun) {
  const Eigen::Vector3d rh = r.normalized();
  const Eigen::Vector3d sh = (r - r_sun).normalized();
  Eigen::Vector3d t = (sh - sh.dot(rh) * rh);
  t = t.norm() > 1e-6 ? t.normalized() : rh.unitOrthogonal();
  const Eigen::Vector3d w = rh.cross(t);
  const double h = kR / r.norm(), k = std::sqrt(1.0 - h * h);
  std::vector<Eigen::Vector3d> n = {rh, -rh, sh, -sh, t, w, -t, h * rh + k * t, -(h * rh + k * t), h * rh + k * w};
  for (double a : {0.1, 0.5, 1.0, 1.3, 1.55})
    n.push_back((std::cos(a) * rh + std::sin(a) * (t + w).normalized()).normalized());
  return n;
}

std::vector<ModelCase> shipped_cases() {
  return {
      {"gravity", "gravity", {}, "acs3", false},
      // ν comes in the context (the geometric fraction here: the hard shadow's 0 and 1 are among its values).
      {"srp.optical", "srp.optical", {}, "acs3", false},
      {"prp.spherical.optical knocke", "prp.spherical.optical", {}, "acs3", true},
      {"prp.spherical.optical ideal optics", "prp.spherical.optical", {}, "ideal", true},
      {"prp.spherical.optical map-zonal", "prp.spherical.optical", {{"flux", "map-zonal"}}, "acs3", true},
      {"prp.spherical.ideal", "prp.spherical.ideal", {}, "acs3", true},
  };
}

// Sweeps the grid for one built model: every result finite. Returns the number of evaluations.
long long sweep_is_finite(const Built& b, int spread) {
  long long n = 0;
  const std::vector<Eigen::Vector3d> suns = {kAu * Eigen::Vector3d::UnitX(),
                                             kAu * Eigen::Vector3d(0.3, 0.9, 0.3).normalized()};
  for (const Eigen::Vector3d& r_sun : suns)
    for (double alt : kAltitudesKm)
      for (const Eigen::Vector3d& u : directions(spread)) {
        const Eigen::Vector3d r = (kR + alt * 1e3) * u;
        for (const Eigen::Vector3d& nn : normals(r, r_sun)) {
          const EvalContext ctx = context(r, nn, r_sun);
          const Eigen::Vector3d a = b.model->acceleration_gcrf_mps2(ctx);
          ++n;
          if (!a.allFinite()) {
            ADD_FAILURE() << b.c.label << ": non-finite [" << a.transpose() << "] at " << describe(ctx);
            return n;
          }
          // Sanity bound: gravity < 10 m/s² at 150 km, radiation pressure < 1 mm/s² (a_c = 0.045 mm/s²).
          EXPECT_LT(a.norm(), b.c.model == "gravity" ? 10.0 : 1e-3) << b.c.label << " at " << describe(ctx);
        }
      }
  return n;
}

// Positions on the shadow boundaries: along the great circle through the anti-Sun direction at
// altitude `alt`, bisect the penumbra boundary (shadow function = 0) and the umbra boundary
// (ν = 0 → ν > 0), then evaluate just inside, on and just outside each.
long long shadow_boundaries_are_finite(const Built& b) {
  long long n = 0;
  const Eigen::Vector3d r_sun = kAu * Eigen::Vector3d::UnitX();
  for (double alt : kAltitudesKm) {
    const double rr = kR + alt * 1e3;
    auto pos = [&](double theta) {  // theta from the anti-Sun direction, in the x-y plane
      return Eigen::Vector3d(-rr * std::cos(theta), rr * std::sin(theta), 0.0);
    };
    auto bisect = [&](auto inside) {  // inside(0) true (anti-Sun), inside(π/2) false
      double lo = 0.0, hi = kPi / 2;
      for (int i = 0; i < 200 && hi - lo > 1e-15; ++i) {
        const double m = 0.5 * (lo + hi);
        (inside(m) ? lo : hi) = m;
      }
      return 0.5 * (lo + hi);
    };
    const double th_pen = bisect([&](double th) { return radiation::shadow_event_function(pos(th), r_sun) <= 0.0; });
    const double th_umb = bisect([&](double th) { return radiation::fractional_shadow_factor(pos(th), r_sun) <= 0.0; });
    for (double th0 : {th_pen, th_umb})
      for (double d : {-1e-9, -1e-12, 0.0, 1e-12, 1e-9}) {
        const Eigen::Vector3d r = pos(th0 + d);
        for (const Eigen::Vector3d& nn : normals(r, r_sun)) {
          const EvalContext ctx = context(r, nn, r_sun);
          EXPECT_GE(ctx.sun_fraction, 0.0);
          EXPECT_LE(ctx.sun_fraction, 1.0);
          const Eigen::Vector3d a = b.model->acceleration_gcrf_mps2(ctx);
          ++n;
          if (!a.allFinite()) {
            ADD_FAILURE() << b.c.label << ": non-finite at a shadow boundary, " << describe(ctx);
            return n;
          }
        }
      }
  }
  return n;
}

// Continuity in the sail's tilt α⊕ (n̂ = cos α r̂ + sin α t̂) across α_b = π/2 − φ (case a | b)
// and across α = π/2 (edge-on: in and out faces swap). On a grid of step δ around the boundary,
// the change over the step that contains it may not exceed 3× the largest change over the
// neighbouring steps (plus rounding): a jump there would stand out. And the change over ±1e-9
// rad around the boundary must be within the slope the grid shows.
// `rel_allowed`: a jump allowed on top, relative to |a| (0 for the analytical models).
void continuous_across(const Built& b, const Eigen::Vector3d& r, const Eigen::Vector3d& t_hat, double alpha_b,
                       const Eigen::Vector3d& r_sun, const char* which, double rel_allowed) {
  const Eigen::Vector3d rh = r.normalized();
  auto acc = [&](double alpha) {
    const Eigen::Vector3d n = std::cos(alpha) * rh + std::sin(alpha) * t_hat;
    return b.model->acceleration_gcrf_mps2(context(r, n, r_sun));
  };
  const double delta = 1e-4;
  const int half = 20;
  std::vector<double> steps;
  double scale = 0.0, max_other = 0.0, across = 0.0;
  Eigen::Vector3d prev = acc(alpha_b - (half + 0.5) * delta);
  for (int k = -half; k <= half; ++k) {
    const Eigen::Vector3d cur = acc(alpha_b + (k + 0.5) * delta);  // steps k-1/2 → k+1/2; k = 0 spans α_b
    const double d = (cur - prev).norm();
    scale = std::max(scale, cur.norm());
    if (k == 0)
      across = d;
    else
      max_other = std::max(max_other, d);
    prev = cur;
  }
  const double floor = (1e-12 + rel_allowed) * scale + 1e-30;
  EXPECT_LE(across, 3.0 * max_other + floor)
      << b.c.label << ": jump across " << which << " at alt " << (r.norm() - kR) / 1e3 << " km: " << across
      << " vs neighbouring steps <= " << max_other << " (|a| ~ " << scale << ")";
  const double slope = max_other / delta;
  const double eps = 1e-9;
  const double tiny = (acc(alpha_b + eps) - acc(alpha_b - eps)).norm();
  EXPECT_LE(tiny, 3.0 * slope * 2 * eps + floor)
      << b.c.label << ": jump within ±1e-9 rad of " << which << " at alt " << (r.norm() - kR) / 1e3 << " km: " << tiny
      << " (relative " << tiny / scale << "), slope x 2e-9 = " << slope * 2 * eps;
  const Eigen::Vector3d at = acc(alpha_b);
  EXPECT_TRUE(at.allFinite()) << b.c.label << " exactly on " << which;
}

int continuity_checks(const Built& b, int spread, const std::vector<double>& altitudes_km = kAltitudesKm,
                      int max_directions = 1000, double rel_allowed = 0.0) {
  int n = 0;
  const Eigen::Vector3d r_sun = kAu * Eigen::Vector3d(0.3, 0.9, 0.3).normalized();
  std::vector<Eigen::Vector3d> dirs = directions(spread);
  if (static_cast<int>(dirs.size()) > max_directions) dirs.resize(max_directions);
  for (double alt : altitudes_km)
    for (const Eigen::Vector3d& u : dirs) {
      const Eigen::Vector3d r = (kR + alt * 1e3) * u;
      const Eigen::Vector3d t = u.unitOrthogonal();
      const double phi = std::asin(kR / r.norm());
      // Case boundary on the front (α_b) and, mirrored, on the back (π − α_b); edge-on.
      continuous_across(b, r, t, kPi / 2 - phi, r_sun, "alpha + phi = pi/2", rel_allowed);
      continuous_across(b, r, t, kPi / 2 + phi, r_sun, "alpha + phi = pi/2 (back face)", rel_allowed);
      continuous_across(b, r, t, kPi / 2, r_sun, "edge-on", rel_allowed);
      n += 3;
    }
  return n;
}

std::unique_ptr<Built> build_or_fail(const ModelCase& c) {
  try {
    return build(c);
  } catch (const std::exception& e) {
    ADD_FAILURE() << c.label << ": cannot create: " << e.what();
  }
  return nullptr;
}

// `spread`: extra directions of the grid.
void run_all(const ModelCase& c, int spread = 40) {
  SCOPED_TRACE(c.label);
  const std::unique_ptr<Built> b = build_or_fail(c);
  if (!b) return;
  const long long n = sweep_is_finite(*b, spread) + shadow_boundaries_are_finite(*b);
  int cont = 0;
  if (c.prp) cont = continuity_checks(*b, spread / 8);
  ::testing::Test::RecordProperty("evaluations", std::to_string(n));
  ::testing::Test::RecordProperty("continuity_checks", cont);
  EXPECT_GT(n, 3000);
}

class ShippedModel : public ::testing::TestWithParam<ModelCase> {};

TEST_P(ShippedModel, FiniteOnTheWholeGridAndContinuousAcrossCaseBoundaries) {
  ASSERT_TRUE(registry().has_model(GetParam().model))
      << GetParam().model << " not loaded from " << SAILFORCE_TEST_PLUGIN_DIR;
  run_all(GetParam());
}

INSTANTIATE_TEST_SUITE_P(All, ShippedModel, ::testing::ValuesIn(shipped_cases()),
                         [](const ::testing::TestParamInfo<ModelCase>& i) {
                           std::string s = i.param.label;
                           for (char& ch : s)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return s;
                         });

TEST(GriddedModel, FiniteOnTheWholeGridAndContinuousAcrossCaseBoundaries) {
  if (!registry().has_model("prp.gridded")) {
    std::string why = "no plugin in " + std::string(SAILFORCE_TEST_PLUGIN_DIR) + " provides prp.gridded";
    for (const auto& e : registry().report())
      if (e.file.filename().string().find("gridded") != std::string::npos) why += "; " + e.message;
    GTEST_SKIP() << why << " (plugins/prp_gridded not built yet)";
  }
  // A quadrature over the visible cap (n_beta x n_psi nodes laid out from the sail's nadir angle):
  // 1. finite on the whole grid (all directions and normals, fewer directions: it is costly);
  const std::unique_ptr<Built> fine = build_or_fail({"prp.gridded", "prp.gridded", {}, "acs3", true});
  if (!fine) return;
  EXPECT_GT(sweep_is_finite(*fine, 0) + shadow_boundaries_are_finite(*fine), 3000);
  // 2. at its default resolution (16 x 32) its quadrature error swings within ~1e-4 rad of the
  //    boundary alpha + phi = pi/2, where the sail-plane cut nears the horizon: up to ~2 % of |a|
  //    over one grid step at 5000 km, continuous on a finer scale and gone with resolution;
  //    bounded here so that it cannot grow unnoticed (docs/hardening.md, findings);
  const std::vector<double> alts = {150, 715, 5000, 35786, 100000};
  continuity_checks(*fine, 0, alts, 3, 0.05);
  // 3. at 64 x 128 nodes it is continuous across both boundaries by the same rule as the
  //    analytical models.
  const std::unique_ptr<Built> hires =
      build_or_fail({"prp.gridded 64x128", "prp.gridded", {}, "acs3", true, {{"n_beta", 64}, {"n_psi", 128}}});
  if (!hires) return;
  continuity_checks(*hires, 0, alts, 2, 0.0);
}

}  // namespace
