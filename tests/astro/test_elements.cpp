#include <sailforce/astro/elements.hpp>
#include <sailforce/constants.hpp>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

namespace sa = sailforce::astro;
using sailforce::kDegToRad;
using sailforce::kEarthMu_m3ps2;
using sailforce::kPi;
using sailforce::kTwoPi;

namespace {

constexpr double kMu = kEarthMu_m3ps2;

// Smallest signed difference between two angles.
double angle_diff(double a, double b) { return std::remainder(a - b, kTwoPi); }

void expect_in_range(const sa::KeplerElements& el) {
  EXPECT_GE(el.inclination_rad, 0.0);
  EXPECT_LE(el.inclination_rad, kPi);
  for (double a : {el.raan_rad, el.arg_perigee_rad, el.true_anomaly_rad}) {
    EXPECT_GE(a, 0.0);
    EXPECT_LT(a, kTwoPi);
  }
}

// Relative tolerance on |r| and |v|: conversions lose a few ulps, more for high e.
void expect_states_near(const sa::CartesianState& a, const sa::CartesianState& b, double rel) {
  EXPECT_LT((a.r_m - b.r_m).norm(), rel * b.r_m.norm()) << a.r_m.transpose() << " vs " << b.r_m.transpose();
  EXPECT_LT((a.v_mps - b.v_mps).norm(), rel * b.v_mps.norm()) << a.v_mps.transpose() << " vs " << b.v_mps.transpose();
}

}  // namespace

TEST(Elements, CircularEquatorial7000kmByHand) {
  // Circular speed v = √(μ/r) = √(3.986004415e14 / 7e6) = 7546.053 m/s.
  const double r = 7.0e6;
  const double vc = std::sqrt(kMu / r);
  EXPECT_NEAR(vc, 7546.053, 1e-3);
  sa::KeplerElements el{r, 0.0, 0.0, 0.0, 0.0, 0.0};
  sa::CartesianState s = sa::elements_to_cartesian(el, kMu);
  EXPECT_NEAR((s.r_m - Eigen::Vector3d(r, 0, 0)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((s.v_mps - Eigen::Vector3d(0, vc, 0)).norm(), 0.0, 1e-12);

  el.true_anomaly_rad = kPi / 2;  // a quarter orbit later: r along +y, v along −x
  s = sa::elements_to_cartesian(el, kMu);
  EXPECT_NEAR((s.r_m - Eigen::Vector3d(0, r, 0)).norm(), 0.0, 1e-8);
  EXPECT_NEAR((s.v_mps - Eigen::Vector3d(-vc, 0, 0)).norm(), 0.0, 1e-11);

  const sa::KeplerElements back =
      sa::cartesian_to_elements({Eigen::Vector3d(0, r, 0), Eigen::Vector3d(-vc, 0, 0)}, kMu);
  EXPECT_NEAR(back.semi_major_axis_m, r, 1e-6);
  EXPECT_LT(back.eccentricity, 1e-14);
  EXPECT_EQ(back.inclination_rad, 0.0);
  EXPECT_EQ(back.raan_rad, 0.0);
  EXPECT_EQ(back.arg_perigee_rad, 0.0);
  EXPECT_NEAR(back.true_anomaly_rad, kPi / 2, 1e-15);  // true longitude
}

TEST(Elements, PolarOrbitAtTheNodeByHand) {
  // Ω = 90°, i = 90°, u = 0: the node is along +y; ĥ = (sin i sin Ω, −sin i cos Ω, cos i) = x̂,
  // so the velocity at the ascending node is along ĥ × N̂ = x̂ × ŷ = +z.
  const double r = 7.0e6;
  const double vc = std::sqrt(kMu / r);
  const sa::CartesianState s = sa::elements_to_cartesian({r, 0.0, 90 * kDegToRad, 90 * kDegToRad, 0.0, 0.0}, kMu);
  EXPECT_NEAR((s.r_m - Eigen::Vector3d(0, r, 0)).norm(), 0.0, 1e-8);
  EXPECT_NEAR((s.v_mps - Eigen::Vector3d(0, 0, vc)).norm(), 0.0, 1e-11);
  EXPECT_NEAR(sa::argument_of_latitude_rad(s), 0.0, 1e-15);
}

TEST(Elements, EllipseAtPerigeeAndApogeeFollowsVisViva) {
  const double a = 8.0e6;
  const double e = 0.1;
  const double i = 30 * kDegToRad;
  const double raan = 40 * kDegToRad;
  for (double nu : {0.0, kPi}) {
    const sa::CartesianState s = sa::elements_to_cartesian({a, e, i, raan, 50 * kDegToRad, nu}, kMu);
    const double r_expected = nu == 0.0 ? a * (1 - e) : a * (1 + e);
    EXPECT_NEAR(s.r_m.norm(), r_expected, 1e-7);
    EXPECT_NEAR(s.v_mps.norm(), std::sqrt(kMu * (2 / r_expected - 1 / a)), 1e-9);  // vis-viva
    EXPECT_NEAR(s.r_m.dot(s.v_mps) / (s.r_m.norm() * s.v_mps.norm()), 0.0, 1e-15);
    const Eigen::Vector3d h_hat = s.r_m.cross(s.v_mps).normalized();
    const Eigen::Vector3d h_expected(std::sin(i) * std::sin(raan), -std::sin(i) * std::cos(raan), std::cos(i));
    EXPECT_NEAR((h_hat - h_expected).norm(), 0.0, 1e-15);
  }
}

TEST(Elements, RandomEllipticRoundTripsRecoverTheElements) {
  std::mt19937_64 rng(20230115);
  std::uniform_real_distribution<double> ua(6.6e6, 4.5e7), ue(1e-3, 0.9), ui(1e-3, kPi - 1e-3), uang(0.0, kTwoPi);
  for (int k = 0; k < 2000; ++k) {
    const sa::KeplerElements el{ua(rng), ue(rng), ui(rng), uang(rng), uang(rng), uang(rng)};
    const sa::KeplerElements back = sa::cartesian_to_elements(sa::elements_to_cartesian(el, kMu), kMu);
    expect_in_range(back);
    EXPECT_NEAR(back.semi_major_axis_m / el.semi_major_axis_m, 1.0, 1e-12);
    EXPECT_NEAR(back.eccentricity, el.eccentricity, 1e-12);
    EXPECT_NEAR(back.inclination_rad, el.inclination_rad, 1e-12);
    EXPECT_NEAR(angle_diff(back.raan_rad, el.raan_rad), 0.0, 1e-11);
    EXPECT_NEAR(angle_diff(back.arg_perigee_rad, el.arg_perigee_rad), 0.0, 1e-9);
    EXPECT_NEAR(angle_diff(back.true_anomaly_rad, el.true_anomaly_rad), 0.0, 1e-9);
  }
}

TEST(Elements, RandomBoundStatesRoundTripThroughElements) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> un(0.0, 1.0);
  std::uniform_real_distribution<double> ur(6.6e6, 4.0e7), uf(0.05, 0.97);
  for (int k = 0; k < 2000; ++k) {
    const Eigen::Vector3d r_hat = Eigen::Vector3d(un(rng), un(rng), un(rng)).normalized();
    const Eigen::Vector3d v_hat = Eigen::Vector3d(un(rng), un(rng), un(rng)).normalized();
    const double r = ur(rng);
    const double v = uf(rng) * std::sqrt(2 * kMu / r);  // below escape speed: elliptic
    const sa::CartesianState s{r * r_hat, v * v_hat};
    const sa::KeplerElements el = sa::cartesian_to_elements(s, kMu);
    expect_in_range(el);
    ASSERT_LT(el.eccentricity, 1.0);
    expect_states_near(sa::elements_to_cartesian(el, kMu), s, 1e-11);
  }
}

TEST(Elements, DegenerateOrbitsFollowTheDocumentedConventions) {
  const double a = 7.1e6;
  const double raan = 1.1;
  const double argp = 2.3;
  const double nu = 0.4;
  struct Case {
    const char* name;
    double e, i;
    double raan_expected, argp_expected, nu_expected;
  };
  // Hand-derived: e = 0 → ω := 0, ν := ω + ν. i = 0 → Ω := 0, ω := Ω + ω (longitude of periapsis).
  // i = π: R3(Ω)R1(π)R3(ω) = R3(Ω − ω)R1(π) = R3(0)R1(π)R3(ω − Ω), so Ω := 0 and ω := ω − Ω.
  const Case cases[] = {
      {"circular inclined", 0.0, 0.9, raan, 0.0, argp + nu},
      {"elliptic equatorial", 0.2, 0.0, 0.0, raan + argp, nu},
      {"circular equatorial", 0.0, 0.0, 0.0, 0.0, raan + argp + nu},
      {"elliptic retrograde equatorial", 0.2, kPi, 0.0, argp - raan, nu},
      {"circular retrograde equatorial", 0.0, kPi, 0.0, 0.0, argp - raan + nu},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const sa::KeplerElements in{a, c.e, c.i, raan, argp, nu};
    const sa::CartesianState s = sa::elements_to_cartesian(in, kMu);
    const sa::KeplerElements out = sa::cartesian_to_elements(s, kMu);
    expect_in_range(out);
    EXPECT_NEAR(out.semi_major_axis_m / a, 1.0, 1e-12);
    EXPECT_NEAR(out.eccentricity, c.e, 1e-12);
    EXPECT_NEAR(out.inclination_rad, c.i, 1e-12);
    EXPECT_NEAR(angle_diff(out.raan_rad, c.raan_expected), 0.0, 1e-12);
    EXPECT_NEAR(angle_diff(out.arg_perigee_rad, c.argp_expected), 0.0, 1e-10);
    EXPECT_NEAR(angle_diff(out.true_anomaly_rad, c.nu_expected), 0.0, 1e-10);
    expect_states_near(sa::elements_to_cartesian(out, kMu), s, 1e-12);
  }
}

TEST(Elements, NearDegenerateRandomStatesRoundTrip) {
  // e and i straddling the thresholds, near-polar and retrograde planes.
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> uang(0.0, kTwoPi), ua(6.7e6, 3.0e7);
  const double eccs[] = {0.0, 1e-14, 1e-12, 1e-11, 1e-9, 1e-6, 0.01, 0.7};
  const double incs[] = {
      0.0,        1e-14, 1e-12, 1e-10, 1e-6, 89.999 * kDegToRad, kPi / 2, 98.249 * kDegToRad, 150 * kDegToRad,
      kPi - 1e-9, kPi};
  for (double e : eccs) {
    for (double i : incs) {
      for (int k = 0; k < 20; ++k) {
        const sa::KeplerElements in{ua(rng), e, i, uang(rng), uang(rng), uang(rng)};
        const sa::CartesianState s = sa::elements_to_cartesian(in, kMu);
        const sa::KeplerElements out = sa::cartesian_to_elements(s, kMu);
        expect_in_range(out);
        EXPECT_NEAR(out.eccentricity, e, 1e-12);
        EXPECT_NEAR(out.inclination_rad, i, 1e-9);
        expect_states_near(sa::elements_to_cartesian(out, kMu), s, 1e-11);
        // u = ω + ν, or the true longitude when equatorial. For sin i between ≈ the threshold
        // and 1e-6 the node (and with it u) is ill-conditioned from a state (noise ≈ 1e-16/sin i,
        // and either side of the threshold may be taken): not checked there.
        const double sin_i = std::sin(i);
        if (sin_i > 0.1 * sa::kEquatorialSinInclination && sin_i < 1e-6) continue;
        const double u_expected =
            sin_i < sa::kEquatorialSinInclination
                ? (i < 1.0 ? in.raan_rad + in.arg_perigee_rad : in.arg_perigee_rad - in.raan_rad) + in.true_anomaly_rad
                : in.arg_perigee_rad + in.true_anomaly_rad;
        EXPECT_NEAR(angle_diff(sa::argument_of_latitude_rad(s), u_expected), 0.0, 1e-9);
      }
    }
  }
}

TEST(Elements, HyperbolicStateConvertsWithoutCrashing) {
  // At periapsis on the x axis, v ⊥ r: e = r v²/μ − 1 and a = 1/(2/r − v²/μ).
  // v = 1.2 v_esc → r v²/μ = 1.44 · 2 = 2.88: e = 1.88, a = −r/0.88.
  const double r = 7.0e6;
  const double v = 1.2 * std::sqrt(2 * kMu / r);
  const sa::KeplerElements el = sa::cartesian_to_elements({Eigen::Vector3d(r, 0, 0), Eigen::Vector3d(0, v, 0)}, kMu);
  EXPECT_NEAR(el.eccentricity, 1.88, 1e-12);
  EXPECT_NEAR(el.semi_major_axis_m, -r / 0.88, 1e-4);
  EXPECT_NEAR(angle_diff(el.true_anomaly_rad, 0.0), 0.0, 1e-12);
  EXPECT_EQ(el.inclination_rad, 0.0);

  // Escaping away from periapsis, inclined.
  const sa::KeplerElements el2 =
      sa::cartesian_to_elements({Eigen::Vector3d(9e6, 2e6, -3e6), Eigen::Vector3d(3000, 11000, 4000)}, kMu);
  EXPECT_GT(el2.eccentricity, 1.0);
  EXPECT_LT(el2.semi_major_axis_m, 0.0);
  expect_in_range(el2);

  // Parabolic: exactly escape speed → e = 1, |a| huge or infinite; must not throw.
  const sa::KeplerElements el3 =
      sa::cartesian_to_elements({Eigen::Vector3d(r, 0, 0), Eigen::Vector3d(0, std::sqrt(2 * kMu / r), 0)}, kMu);
  EXPECT_NEAR(el3.eccentricity, 1.0, 1e-12);
  EXPECT_GT(std::abs(el3.semi_major_axis_m), 1e12);
}

TEST(Elements, InvalidInputsThrow) {
  EXPECT_THROW((void)sa::elements_to_cartesian({7e6, 1.0, 0, 0, 0, 0}, kMu), std::invalid_argument);
  EXPECT_THROW((void)sa::elements_to_cartesian({7e6, 1.5, 0, 0, 0, 0}, kMu), std::invalid_argument);
  EXPECT_THROW((void)sa::elements_to_cartesian({7e6, -0.1, 0, 0, 0, 0}, kMu), std::invalid_argument);
  EXPECT_THROW((void)sa::elements_to_cartesian({-7e6, 0.1, 0, 0, 0, 0}, kMu), std::invalid_argument);
  EXPECT_THROW((void)sa::elements_to_cartesian({0.0, 0.1, 0, 0, 0, 0}, kMu), std::invalid_argument);
  EXPECT_THROW((void)sa::elements_to_cartesian({7e6, 0.1, std::nan(""), 0, 0, 0}, kMu), std::invalid_argument);
  EXPECT_THROW((void)sa::elements_to_cartesian({7e6, 0.1, 0, 0, 0, 0}, 0.0), std::invalid_argument);
  // Rectilinear (v ∥ r) and r = 0: the plane is undefined.
  EXPECT_THROW((void)sa::cartesian_to_elements({Eigen::Vector3d(7e6, 0, 0), Eigen::Vector3d(100, 0, 0)}, kMu),
               std::invalid_argument);
  EXPECT_THROW((void)sa::cartesian_to_elements({Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 1, 0)}, kMu),
               std::invalid_argument);
  EXPECT_THROW((void)sa::argument_of_latitude_rad(
                   {Eigen::Vector3d(7e6, 0, 0), Eigen::Vector3d(std::numeric_limits<double>::infinity(), 0, 0)}),
               std::invalid_argument);
}

TEST(Elements, ArgumentOfLatitudeIsNinetyDegreesAtMaximumLatitude) {
  // Highest point of a prograde inclined orbit: z maximal, u = 90°.
  const double i = 51.6 * kDegToRad;
  const double r = 6.8e6;
  const double vc = std::sqrt(kMu / r);
  // Node along x, so at u = 90° the position is r (0, cos i, sin i), velocity −vc x̂.
  const sa::CartesianState s{r * Eigen::Vector3d(0, std::cos(i), std::sin(i)), Eigen::Vector3d(-vc, 0, 0)};
  EXPECT_NEAR(sa::argument_of_latitude_rad(s), kPi / 2, 1e-15);
  const sa::KeplerElements el = sa::cartesian_to_elements(s, kMu);
  EXPECT_NEAR(el.inclination_rad, i, 1e-15);
  EXPECT_NEAR(el.raan_rad, 0.0, 1e-15);
}

TEST(Elements, WrapTwoPiStaysInRange) {
  EXPECT_EQ(sa::wrap_two_pi(0.0), 0.0);
  EXPECT_NEAR(sa::wrap_two_pi(-kPi / 2), 1.5 * kPi, 1e-15);
  EXPECT_NEAR(sa::wrap_two_pi(5 * kTwoPi + 1.0), 1.0, 1e-13);
  const double tiny = sa::wrap_two_pi(-1e-20);
  EXPECT_GE(tiny, 0.0);
  EXPECT_LT(tiny, kTwoPi);
}

// osculating_semi_major_axis_m: the semi-major axis of known ellipses (elements → state, an
// independent path) and, bit for bit, cartesian_to_elements's, with its exceptions and messages.
TEST(Elements, OsculatingSemiMajorAxisAloneMatchesTheFullConversion) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 2000; ++i) {
    const sa::KeplerElements el{6.6e6 + 4e7 * u(rng), 0.9 * u(rng),    kPi * u(rng),
                                kTwoPi * u(rng),      kTwoPi * u(rng), kTwoPi * u(rng)};
    const sa::CartesianState cs = sa::elements_to_cartesian(el, kMu);
    const double a = sa::osculating_semi_major_axis_m(cs, kMu);
    EXPECT_NEAR(a, el.semi_major_axis_m, 1e-10 * el.semi_major_axis_m) << i;
    EXPECT_EQ(a, sa::cartesian_to_elements(cs, kMu).semi_major_axis_m) << i;
  }
  const auto message = [](auto f) {
    try {
      f();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  const sa::CartesianState bad[] = {{Eigen::Vector3d(7e6, 0, 0), Eigen::Vector3d(100, 0, 0)},
                                    {Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 1, 0)},
                                    {Eigen::Vector3d(7e6, 0, 0), Eigen::Vector3d(std::nan(""), 7e3, 0)}};
  for (const auto& cs : bad)
    EXPECT_EQ(message([&] { (void)sa::osculating_semi_major_axis_m(cs, kMu); }),
              message([&] { (void)sa::cartesian_to_elements(cs, kMu); }));
  const sa::CartesianState ok{Eigen::Vector3d(7e6, 0, 0), Eigen::Vector3d(0, 7.5e3, 0)};
  EXPECT_EQ(message([&] { (void)sa::osculating_semi_major_axis_m(ok, -1.0); }),
            message([&] { (void)sa::cartesian_to_elements(ok, -1.0); }));
}
