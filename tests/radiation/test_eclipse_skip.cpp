// The eclipse locator skips the 5 s sub-interval scan of a sample pair when neither event
// function can reach zero on it (shadow_event_rate_bound_radps). Checked here: the rate bound
// against finite differences of both event functions along Hermite arcs of circular and
// eccentric orbits (LEO to GEO, several sample spacings), and the located events against the
// full scan, re-implemented below as the reference (every pair scanned at ≤ 5 s, bisected to
// 1e-6 s), on orbits with grazing and deep eclipses.
#include <sailforce/radiation/eclipse_events.hpp>
#include <sailforce/radiation/shadow.hpp>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <vector>

namespace {

using Eigen::Vector3d;
namespace sr = sailforce::radiation;

constexpr double kPi = 3.14159265358979323846;
constexpr double kMu = 398600.4415e9;
constexpr double kAu = 1.495978707e11;

// A Kepler orbit (perigee radius rp, eccentricity e) in a plane tilted by `tilt` about x.
struct Kepler {
  double a, e, n, tilt;
  Kepler(double rp, double ecc, double tilt_rad)
      : a(rp / (1 - ecc)), e(ecc), n(std::sqrt(kMu / (a * a * a))), tilt(tilt_rad) {}
  void at(double t, Vector3d& r, Vector3d& v) const {
    const double m = n * t;
    double E = m;
    for (int k = 0; k < 50; ++k) E -= (E - e * std::sin(E) - m) / (1 - e * std::cos(E));
    const double b = a * std::sqrt(1 - e * e), edot = n / (1 - e * std::cos(E));
    const Vector3d p(a * (std::cos(E) - e), b * std::sin(E), 0), q(-a * std::sin(E) * edot, b * std::cos(E) * edot, 0);
    const Eigen::Matrix3d rot = Eigen::AngleAxisd(tilt, Vector3d::UnitX()).toRotationMatrix();
    r = rot * p;
    v = rot * q;
  }
  double period() const { return 2 * kPi / n; }
};

Vector3d sun_dir(double beta) { return kAu * Vector3d(std::cos(beta), 0, std::sin(beta)); }

TEST(EclipseSkip, RateBoundHoldsAlongHermiteArcs) {
  const Vector3d sun = sun_dir(0.2);
  for (const Kepler& o : {Kepler(7093e3, 0.0, 0.3), Kepler(6578e3, 0.0, 0.0), Kepler(6678e3, 0.7, 0.1),
                          Kepler(42164e3, 0.0, 0.4), Kepler(6800e3, 0.2, 1.2)}) {
    for (const double h : {5.0, 60.0, 300.0}) {
      double worst_ratio = 0.0;
      for (double t0 = 0; t0 < o.period(); t0 += o.period() / 97) {
        Vector3d r0, v0, r1, v1;
        o.at(t0, r0, v0);
        o.at(t0 + h, r1, v1);
        const double bound = sr::shadow_event_rate_bound_radps(h, r0, v0, r1, v1, sun.norm());
        if (!std::isfinite(bound)) continue;
        constexpr int kSteps = 400;
        auto g = [&](int k) {
          return sr::shadow_event_values(sr::hermite_position_m(0, r0, v0, h, r1, v1, h * k / kSteps), sun);
        };
        sr::ShadowEventValues prev = g(0);
        for (int k = 1; k <= kSteps; ++k) {
          const sr::ShadowEventValues cur = g(k);
          const double dt = h / kSteps;
          const double rate = std::max(std::abs(cur.penumbra - prev.penumbra), std::abs(cur.umbra - prev.umbra)) / dt;
          worst_ratio = std::max(worst_ratio, rate / bound);
          prev = cur;
        }
      }
      EXPECT_LE(worst_ratio, 1.0) << "a = " << o.a << ", e = " << o.e << ", h = " << h;
      EXPECT_GT(worst_ratio, 0.05) << "bound uselessly loose: a = " << o.a << ", h = " << h;
    }
  }
}

TEST(EclipseSkip, NoBoundBelowTheSurface) {
  const Vector3d r(6000e3, 0, 0), v(0, 7.5e3, 0);
  EXPECT_TRUE(std::isinf(sr::shadow_event_rate_bound_radps(60.0, r, v, r, v, kAu)));
}

// The reference: every pair scanned at ≤ 5 s sub-intervals, each bracket bisected to 1e-6 s.
std::vector<sr::EclipseEvent> full_scan(const std::vector<double>& t, const std::vector<Vector3d>& r,
                                        const std::vector<Vector3d>& v, const Vector3d& sun) {
  std::vector<sr::EclipseEvent> out;
  for (std::size_t i = 0; i + 1 < t.size(); ++i) {
    const double ta = t[i], tb = t[i + 1];
    auto g = [&](double tt, bool umbra) {
      const sr::ShadowEventValues e =
          sr::shadow_event_values(sr::hermite_position_m(ta, r[i], v[i], tb, r[i + 1], v[i + 1], tt), sun);
      return umbra ? e.umbra : e.penumbra;
    };
    const int pieces = std::max(1, static_cast<int>(std::ceil((tb - ta) / 5.0)));
    for (int k = 1; k <= pieces; ++k) {
      const double lo = ta + (tb - ta) * (k - 1) / pieces, hi = k == pieces ? tb : ta + (tb - ta) * k / pieces;
      std::vector<sr::EclipseEvent> found;
      for (const bool umbra : {false, true}) {
        const double g0 = g(lo, umbra), g1 = g(hi, umbra);
        if ((g0 > 0) == (g1 > 0)) continue;
        double t0 = lo, t1 = hi;
        while (t1 - t0 > 1e-6) {
          const double tm = 0.5 * (t0 + t1);
          ((g(tm, umbra) > 0) == (g0 > 0) ? t0 : t1) = tm;
        }
        const auto kind = umbra ? (g0 > 0 ? sr::EclipseEventKind::kUmbraEntry : sr::EclipseEventKind::kUmbraExit)
                                : (g0 > 0 ? sr::EclipseEventKind::kPenumbraEntry : sr::EclipseEventKind::kPenumbraExit);
        found.push_back({0.5 * (t0 + t1), kind});
      }
      std::sort(found.begin(), found.end(), [](const auto& x, const auto& y) { return x.t_s < y.t_s; });
      out.insert(out.end(), found.begin(), found.end());
    }
  }
  return out;
}

TEST(EclipseSkip, SameEventsAsTheFullScan) {
  // Deep eclipses, a Sun elevation that grazes the shadow (β just below and above the critical
  // one, asin(R/a) = 1.12 rad at 715 km), an eccentric orbit, coarse and fine spacings.
  struct Case {
    Kepler orbit;
    double beta, step;
  };
  const double grazing = std::asin(sailforce::kEarthRadius_m / 7093e3);
  int total = 0;
  for (const Case& c :
       {Case{Kepler(7093e3, 0.0, 0.0), 0.3, 60.0}, Case{Kepler(7093e3, 0.0, 0.0), grazing - 0.01, 60.0},
        Case{Kepler(7093e3, 0.0, 0.0), grazing + 0.004, 60.0}, Case{Kepler(6678e3, 0.6, 0.2), 0.1, 30.0},
        Case{Kepler(7093e3, 0.01, 0.5), 0.0, 300.0}, Case{Kepler(42164e3, 0.0, 0.0), 0.05, 600.0}}) {
    const Vector3d sun = sun_dir(c.beta);
    std::vector<double> t;
    std::vector<Vector3d> r, v;
    sr::EclipseLocator loc([&](double) { return sun; });
    for (double tt = 0; tt <= 3 * c.orbit.period(); tt += c.step) {
      Vector3d ri, vi;
      c.orbit.at(tt, ri, vi);
      t.push_back(tt);
      r.push_back(ri);
      v.push_back(vi);
      loc.add_sample(tt, ri, vi);
    }
    const auto ref = full_scan(t, r, v, sun);
    const auto& got = loc.events();
    ASSERT_EQ(got.size(), ref.size()) << "beta = " << c.beta << ", a = " << c.orbit.a;
    for (std::size_t i = 0; i < ref.size(); ++i) {
      EXPECT_EQ(got[i].kind, ref[i].kind) << i;
      EXPECT_NEAR(got[i].t_s, ref[i].t_s, 2e-6) << i;
    }
    total += static_cast<int>(ref.size());
  }
  EXPECT_GT(total, 20);  // the cases do have eclipses
}

}  // namespace
