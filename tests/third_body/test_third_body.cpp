// The `third-body` model: the Moon from ERFA (distance range; direction against an independent
// low-precision series), Battin's cancellation-free form against the direct differential formula
// in long double, and the plugin's settings errors.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sailforce/astro/moon.hpp>
#include <sailforce/astro/sun.hpp>
#include <sailforce/astro/third_body.hpp>
#include <sailforce/host/registry.hpp>
#include <sailforce/host/toml_reader.hpp>
#include <string>
#include <vector>

#include "third_body.hpp"

namespace {

namespace astro = sailforce::astro;
constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr double kDay_s = 86400.0;
constexpr double kT2023_s = 727012869.184;  // 2023-01-15T00:00:00 UTC as TT seconds since J2000

std::string sci(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3e", v);
  return buf;
}

// Montenbruck & Gill, *Satellite Orbits* (2000) §3.3.2, Eqs. 3.47–3.49: the Moon's ecliptic
// longitude, latitude and distance from five mean arguments, rotated to the equator by the J2000
// obliquity ε = 23.43929111°. Quoted accuracy: a few arcmin, ~500 km. Written here
// independently of ERFA's Meeus series.
Eigen::Vector3d moon_montenbruck_gill_m(double tt_s) {
  const double T = tt_s / (36525.0 * kDay_s);
  auto frac = [](double x) { return x - std::floor(x); };
  const double L0 = frac(0.606433 + 1336.851344 * T);
  const double l = 2 * kPi * frac(0.374897 + 1325.552410 * T);
  const double lp = 2 * kPi * frac(0.993133 + 99.997361 * T);
  const double D = 2 * kPi * frac(0.827361 + 1236.853086 * T);
  const double F = 2 * kPi * frac(0.259086 + 1342.227825 * T);
  const double dL = 22640 * std::sin(l) - 4586 * std::sin(l - 2 * D) + 2370 * std::sin(2 * D) + 769 * std::sin(2 * l) -
                    668 * std::sin(lp) - 412 * std::sin(2 * F) - 212 * std::sin(2 * l - 2 * D) -
                    206 * std::sin(l + lp - 2 * D) + 192 * std::sin(l + 2 * D) - 165 * std::sin(lp - 2 * D) -
                    125 * std::sin(D) - 110 * std::sin(l + lp) + 148 * std::sin(l - lp) - 55 * std::sin(2 * F - 2 * D);
  const double L = 2 * kPi * frac(L0 + dL / 1296.0e3);
  const double S = F + (dL + 412 * std::sin(2 * F) + 541 * std::sin(lp)) / 3600.0 * kDeg;
  const double h = F - 2 * D;
  const double N = -526 * std::sin(h) + 44 * std::sin(l + h) - 31 * std::sin(-l + h) - 23 * std::sin(lp + h) +
                   11 * std::sin(-lp + h) - 25 * std::sin(-2 * l + F) + 21 * std::sin(-l + F);
  const double B = (18520.0 * std::sin(S) + N) / 3600.0 * kDeg;
  const double R = 385000e3 - 20905e3 * std::cos(l) - 3699e3 * std::cos(2 * D - l) - 2956e3 * std::cos(2 * D) -
                   570e3 * std::cos(2 * l) + 246e3 * std::cos(2 * l - 2 * D) - 205e3 * std::cos(lp - 2 * D) -
                   171e3 * std::cos(l + 2 * D) - 152e3 * std::cos(l + lp - 2 * D);
  const Eigen::Vector3d ecl(R * std::cos(L) * std::cos(B), R * std::sin(L) * std::cos(B), R * std::sin(B));
  const double eps = 23.43929111 * kDeg;
  return {ecl.x(), std::cos(eps) * ecl.y() - std::sin(eps) * ecl.z(),
          std::sin(eps) * ecl.y() + std::cos(eps) * ecl.z()};
}

// Perigee and apogee of the Moon over 1950–2050 span 356 400–406 700 km (Meeus, *Astronomical
// Algorithms*, ch. 50); every 3 h over 2023–2024 the distance is inside [356 000, 407 000] km,
// and both ends of the range are nearly reached.
TEST(Moon, DistanceStaysBetweenPerigeeAndApogeeLimits) {
  double lo = 1e30, hi = 0.0;
  for (double t = kT2023_s; t < kT2023_s + 730 * kDay_s; t += 3 * 3600.0) {
    const double d = astro::moon_position_gcrf_m(t).norm();
    lo = std::min(lo, d);
    hi = std::max(hi, d);
  }
  EXPECT_GE(lo, 356000e3);
  EXPECT_LE(hi, 407000e3);
  EXPECT_LE(lo, 360000e3);
  EXPECT_GE(hi, 404000e3);
  RecordProperty("min_distance_km", sci(lo / 1e3));
  RecordProperty("max_distance_km", sci(hi / 1e3));
}

// ERFA's Moon is equatorial (GCRS), in metres: the independent ecliptic series rotated to the
// equator agrees within its own accuracy (an ecliptic-frame or au/km mix-up would be off by
// degrees or by a factor 1e3–1e8).
TEST(Moon, AgreesWithIndependentLowPrecisionSeries) {
  double worst_angle = 0.0, worst_dist = 0.0;
  for (double t = kT2023_s; t < kT2023_s + 60 * kDay_s; t += 0.5 * kDay_s) {
    const Eigen::Vector3d e = astro::moon_position_gcrf_m(t), m = moon_montenbruck_gill_m(t);
    worst_angle = std::max(worst_angle, std::acos(std::min(1.0, e.normalized().dot(m.normalized()))));
    worst_dist = std::max(worst_dist, std::abs(e.norm() - m.norm()));
  }
  EXPECT_LE(worst_angle, 0.3 * kDeg);
  EXPECT_LE(worst_dist, 1500e3);
  RecordProperty("worst_angle_deg", sci(worst_angle / kDeg));
  RecordProperty("worst_distance_km", sci(worst_dist / 1e3));
  EXPECT_THROW(astro::moon_position_gcrf_m(std::nan("")), std::invalid_argument);
}

TEST(ThirdBody, BattinFMatchesItsDefinitionInLongDouble) {
  double worst = 0.0;
  for (double q : {-0.9, -0.3, -1e-3, -1e-8, -1e-14, 1e-14, 1e-9, 2e-5, 0.01, 0.7, 3.0}) {
    // expm1(1.5 log1p(q)): (1 + q)^{3/2} − 1 without forming 1 + q (which would round q away).
    const long double ref = std::expm1(1.5L * std::log1p(static_cast<long double>(q)));
    const double rel = std::fabs(static_cast<double>((astro::battin_f(q) - ref) / ref));
    worst = std::max(worst, rel);
    EXPECT_LE(rel, 4e-16) << "q = " << q;
  }
  RecordProperty("worst_rel_error", sci(worst));
}

// a = −μ [(r − s)/|r − s|³ + s/|s|³] summed in long double (ε ≈ 1e-19: the cancellation costs
// at most log10(|s|/|r|) ≈ 4.3 digits for the Sun, leaving ~1e-15) against the Battin form in
// double, with ERFA's Moon and the ERFA Sun, for spacecraft from 6700 to 42 000 km.
Eigen::Vector3d direct_long_double(const Eigen::Vector3d& r, const Eigen::Vector3d& s, double mu) {
  long double d[3], sum[3];
  long double d2 = 0, s2 = 0;
  for (int k = 0; k < 3; ++k) {
    d[k] = static_cast<long double>(r[k]) - s[k];
    d2 += d[k] * d[k];
    s2 += static_cast<long double>(s[k]) * s[k];
  }
  const long double d3 = d2 * std::sqrt(d2), s3 = s2 * std::sqrt(s2);
  for (int k = 0; k < 3; ++k) sum[k] = -static_cast<long double>(mu) * (d[k] / d3 + s[k] / s3);
  return {static_cast<double>(sum[0]), static_cast<double>(sum[1]), static_cast<double>(sum[2])};
}

Eigen::Vector3d direct_double(const Eigen::Vector3d& r, const Eigen::Vector3d& s, double mu) {
  const Eigen::Vector3d d = r - s;
  return -mu * (d / std::pow(d.norm(), 3) + s / std::pow(s.norm(), 3));
}

TEST(ThirdBody, CancellationFreeFormMatchesDirectFormulaInLongDouble) {
  double worst_moon = 0.0, worst_sun = 0.0, naive_sun = 0.0;
  for (int k = 0; k < 40; ++k) {
    const double t = kT2023_s + k * 2.3 * kDay_s;
    const Eigen::Vector3d moon = astro::moon_position_gcrf_m(t), sun = astro::sun_position_gcrf_m(t);
    for (double r_km : {6700.0, 7093.1363, 20000.0, 42000.0}) {
      const double a1 = 0.37 * k, a2 = 1.1 - 0.05 * k;  // direction varies with k
      const Eigen::Vector3d r =
          r_km * 1e3 * Eigen::Vector3d(std::cos(a2) * std::cos(a1), std::cos(a2) * std::sin(a1), std::sin(a2));
      for (int b = 0; b < 2; ++b) {
        const Eigen::Vector3d& s = b == 0 ? moon : sun;
        const double mu = b == 0 ? astro::kMoonMuDe440_m3ps2 : astro::kSunMuDe440_m3ps2;
        const Eigen::Vector3d ref = direct_long_double(r, s, mu);
        const double rel = (astro::third_body_acceleration_mps2(r, s, mu) - ref).norm() / ref.norm();
        EXPECT_LE(rel, 1e-13) << (b == 0 ? "Moon" : "Sun") << " at |r| = " << r_km << " km";
        (b == 0 ? worst_moon : worst_sun) = std::max(b == 0 ? worst_moon : worst_sun, rel);
        if (b == 1) naive_sun = std::max(naive_sun, (direct_double(r, s, mu) - ref).norm() / ref.norm());
      }
    }
  }
  RecordProperty("worst_rel_error_moon", sci(worst_moon));
  RecordProperty("worst_rel_error_sun", sci(worst_sun));
  RecordProperty("naive_double_direct_rel_error_sun", sci(naive_sun));
  // The reason for the form: the direct formula in double is measurably worse for the Sun.
  EXPECT_GT(naive_sun, 10.0 * worst_sun);
}

// Far from the body, a → (μ/|s|³)(3 (r·ŝ) ŝ − r) (the tidal limit), to relative O(|r|/|s|).
TEST(ThirdBody, TidalLimitAndMagnitudesAt715Km) {
  const double t = kT2023_s;
  const Eigen::Vector3d r(7093.1363e3, 0.0, 0.0);
  for (int b = 0; b < 2; ++b) {
    const Eigen::Vector3d s = b == 0 ? astro::moon_position_gcrf_m(t) : astro::sun_position_gcrf_m(t);
    const double mu = b == 0 ? astro::kMoonMuDe440_m3ps2 : astro::kSunMuDe440_m3ps2;
    const Eigen::Vector3d sh = s.normalized();
    const Eigen::Vector3d tidal = mu / std::pow(s.norm(), 3) * (3 * r.dot(sh) * sh - r);
    const Eigen::Vector3d a = astro::third_body_acceleration_mps2(r, s, mu);
    EXPECT_LE((a - tidal).norm(), 3.0 * r.norm() / s.norm() * tidal.norm());
    // Magnitude bounds of the tidal field at 715 km: between μ r/|s|³ and 2 μ r/|s|³.
    EXPECT_GE(a.norm(), 0.99 * mu * r.norm() / std::pow(s.norm(), 3));
    EXPECT_LE(a.norm(), 2.01 * mu * r.norm() / std::pow(s.norm(), 3));
    RecordProperty(b == 0 ? "moon_accel_mps2" : "sun_accel_mps2", sci(a.norm()));
  }
}

// ---------------------------------------------------------------------------------------------
class ThirdBodyConfig : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    registry_ = new sailforce::host::PluginRegistry();
    registry_->load(sailforce::host::SearchPath{{}, {std::filesystem::path(SAILFORCE_TEST_PLUGIN_DIR)}});
  }
  static void TearDownTestSuite() { delete registry_; }
  static std::string create(const std::string& keys) {
    const std::string text = "[[forces]]\nmodel = \"third-body\"\n" + keys;
    const sailforce::ConfigNode root = sailforce::host::read_toml_text(text, "case.toml");
    const sailforce::ConfigNode& table = root.find("forces")->items().at(0);
    try {
      registry_->create("third-body", sailforce::ConfigView(&table, "forces[0] (third-body)"),
                        sailforce::PluginContext{});
    } catch (const sailforce::ConfigError& e) {
      return e.what();
    }
    return "";
  }
  static sailforce::host::PluginRegistry* registry_;
};
sailforce::host::PluginRegistry* ThirdBodyConfig::registry_ = nullptr;

TEST_F(ThirdBodyConfig, ValidBodiesCreate) {
  ASSERT_TRUE(registry_->has_model("third-body"));
  EXPECT_EQ(create(""), "");
  EXPECT_EQ(create("bodies = [\"moon\"]\n"), "");
  EXPECT_EQ(create("bodies = [\"moon\", \"sun\"]\n"), "");
}

TEST_F(ThirdBodyConfig, BadBodiesNameFileLineKeyAndTheValidNames) {
  const std::string prefix = "case.toml:3: forces[0] (third-body): \"bodies\"";
  struct Case {
    std::string keys, what;
  };
  const Case cases[] = {
      {"bodies = [\"sun\", \"mars\"]\n", "unknown body \"mars\"; valid: \"sun\", \"moon\""},
      {"bodies = [\"moon\", \"moon\"]\n", "\"moon\" is listed twice"},
      {"bodies = []\n", "at least one"},
      {"bodies = \"sun\"\n", "must be an array"},
      {"bodies = [3]\n", "must be a string"},
  };
  for (const Case& c : cases) {
    const std::string msg = create(c.keys);
    EXPECT_NE(msg.find(prefix), std::string::npos) << msg;
    EXPECT_NE(msg.find(c.what), std::string::npos) << msg;
  }
  EXPECT_NE(create("bodys = [\"sun\"]\n").find("bodies"), std::string::npos);  // nearest spelling
}

}  // namespace
