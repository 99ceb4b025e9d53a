#include "gravity.hpp"

#include <cmath>

namespace sailforce::gravity {
namespace {
// Unnormalised zonal coefficients J_n = −C_n0 = −√(2n+1)·C̄_n0 of GGM03S (Tapley et al. 2007),
// computed from the fully normalised C̄_n0 of the GGM03S file (degree 2..6).
constexpr std::array<double, 7> kGgm03sJ = {
    0.0, 0.0, 1.0826353865e-3, -2.5325205372e-6, -1.6199892318e-6, -2.2773849743e-7, 5.4068710090e-7};
}  // namespace

GravitySettings parse_gravity_settings(const ConfigView& cfg) {
  cfg.allow_only({"model", "mu_km3_s2", "radius_km", "j2", "zonal_degree", "j3", "j4", "j5", "j6", "field",
                  "field_file", "degree", "order"});
  GravitySettings s;
  if (cfg.has("field")) {
    s.field = cfg.choice("field", {"ggm03s"}, "ggm03s");
    for (const char* key : {"radius_km", "zonal_degree", "j2", "j3", "j4", "j5", "j6"})
      if (cfg.has(key)) cfg.fail(key, "not used with field (the field file has its own radius and zonal terms)");
  } else {
    for (const char* key : {"field_file", "degree", "order"})
      if (cfg.has(key)) cfg.fail(key, "only used with field = \"ggm03s\"");
  }
  s.mu_m3ps2 = cfg.number_or("mu_km3_s2", 398600.4415) * 1e9;
  cfg.require(s.mu_m3ps2 > 0.0, "mu_km3_s2", "must be > 0");
  s.radius_m = cfg.number_or("radius_km", 6378.1363) * 1e3;
  cfg.require(s.radius_m > 0.0, "radius_km", "must be > 0");
  const long long degree = cfg.integer_or("zonal_degree", 0);
  cfg.require(degree == 0 || (degree >= 2 && degree <= 6), "zonal_degree", "must be 0 (point mass) or 2..6");
  for (int n = 2; n <= degree; ++n) s.j[n] = kGgm03sJ[n];
  if (cfg.has("j2")) {
    const ConfigNode* node = cfg.node()->find("j2");
    if (node->kind() == ConfigNode::Kind::kBool) {
      s.j[2] = node->as_bool() ? 1.08263e-3 : 0.0;  // the paper's J2 (model.md §1)
    } else {
      s.j[2] = cfg.number("j2");
      cfg.require(std::abs(s.j[2]) < 1e-1, "j2", "must be a small number (|J2| < 0.1)");
    }
  }
  for (int n = 3; n <= 6; ++n) {
    const std::string key = std::string("j").append(std::to_string(n));
    if (cfg.has(key)) s.j[n] = cfg.number(key);
  }
  for (int n = 2; n <= 6; ++n)
    if (s.j[n] != 0.0) s.max_degree = n;
  if (!s.field.empty()) {
    if (!cfg.has("degree")) cfg.fail("degree", "required with field (0 ≤ order ≤ degree ≤ 180)");
    const long long degree = cfg.integer("degree");
    cfg.require(degree >= 0 && degree <= geopotential::kMaxFieldDegree, "degree", "must be in [0, 180]");
    const long long order = cfg.integer_or("order", degree);
    cfg.require(order >= 0 && order <= degree, "order", "must be in [0, degree]");
    s.field_degree = static_cast<int>(degree);
    s.field_order = static_cast<int>(order);
    s.field_file = cfg.text_or("field_file", kShippedGgm03sFile);
    cfg.require(!s.field_file.empty(), "field_file", "must not be empty");
  }
  return s;
}

std::shared_ptr<const geopotential::SphericalHarmonicField> load_gravity_field(const ConfigView& cfg,
                                                                               const PluginContext& ctx,
                                                                               const GravitySettings& s) {
  const char* key = cfg.has("field_file") ? "field_file" : "field";
  const auto path = ctx.resolve_data(s.field_file, cfg, key);
  try {
    return std::make_shared<const geopotential::SphericalHarmonicField>(
        geopotential::read_field_coefficients(path.string(), s.field_degree, s.field_order));
  } catch (const std::exception& e) {
    cfg.fail(key, e.what());
  }
}

Eigen::Vector3d field_acceleration_gcrf_mps2(const geopotential::SphericalHarmonicField& field,
                                             const Eigen::Vector3d& r_gcrf_m,
                                             const Eigen::Matrix3d& rot_itrf_from_gcrf) {
  return rot_itrf_from_gcrf.transpose() * field.acceleration_body_mps2(rot_itrf_from_gcrf * r_gcrf_m);
}

Eigen::Vector3d zonal_acceleration_mps2(const Eigen::Vector3d& r_m, const GravitySettings& s) {
  if (s.max_degree < 2) return Eigen::Vector3d::Zero();
  // U = −(μ/r) Σ J_n (R/r)^n P_n(u), u = z/r. ∇ with ∂u/∂r⃗ = (ẑ − u r̂)/r:
  // a = (μ/r²) Σ J_n (R/r)^n [ ((n+1) P_n(u) + u P_n'(u)) r̂ − P_n'(u) ẑ ].
  const double r = r_m.norm();
  const double u = r_m.z() / r;
  const Eigen::Vector3d r_hat = r_m / r;
  double p_prev = 1.0, p = u;      // P_0, P_1
  double dp_prev = 0.0, dp = 1.0;  // P_0', P_1'
  double radial = 0.0, polar = 0.0;
  double ratio_n = s.radius_m / r;  // (R/r)^1
  for (int n = 2; n <= s.max_degree; ++n) {
    const double p_next = ((2 * n - 1) * u * p - (n - 1) * p_prev) / n;
    const double dp_next = dp_prev + (2 * n - 1) * p;  // P_n' = P_{n−2}' + (2n−1) P_{n−1}
    p_prev = p;
    p = p_next;
    dp_prev = dp;
    dp = dp_next;
    ratio_n *= s.radius_m / r;
    radial += s.j[n] * ratio_n * ((n + 1) * p + u * dp);
    polar += s.j[n] * ratio_n * dp;
  }
  const double k = s.mu_m3ps2 / (r * r);
  return k * (radial * r_hat - polar * Eigen::Vector3d::UnitZ());
}

}  // namespace sailforce::gravity
