// View factors G_FNS, G_FND, G_FT (model.md §4.3–4.7) against numerical quadrature of their
// defining integrals, written here from the geometry alone:
//   G_FNS,◇ = (3/(2π)) ∫_{A*◇} cos²θ dΩ,  G_FND,◇ = (1/π) ∫_{A*◇} cos θ dΩ,
//   G_FT,◇  = (3/2) ∫_{A*◇} cos θ (l̂·d̂) dΩ,
// with dΩ = cos ϑ dA / l² the solid angle of a cap element seen from the sail.

#include "gauss_legendre.hpp"

#include <sailforce/constants.hpp>
#include <sailforce/radiation/view_factors.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

namespace {

using sailforce::kEarthRadius_m;
using sailforce::kPi;
using sailforce::radiation::CapGeometry;
using sailforce::radiation::SpecularViewFactors;
using sailforce::radiation::ViewFactors;
using sailforce::radiation::test::GaussLegendre;

struct Six {
  double fns_in = 0, fns_out = 0, fnd_in = 0, fnd_out = 0, ft_in = 0, ft_out = 0;
};

// Frame of model.md §7 option 2: ẑ = r̂ (up at the sail), x̂ = in-plane part of n̂_out, so
// n̂_out = (s, 0, c) and d̂ = (r̂ − c n̂_out)/s = (−c, 0, s).
//
// Reference 1, over the sail's sky. A view direction from the sail towards the Earth is
// v̂ = (sin ζ cos ψ, sin ζ sin ψ, −cos ζ), ζ ∈ [0, φ] from nadir, φ = asin H; dΩ = sin ζ dζ dψ.
// The propagation direction of the light is l̂ = −v̂, so
//   u = l̂·n̂_out = c cos ζ − s sin ζ cos ψ   (u > 0: the in face is lit, cos θ = |u|),
//   l̂·d̂ = c sin ζ cos ψ + s cos ζ.
// u = 0 on the ring ζ where cos ψ0 = cot ζ cot α⊕, i.e. beyond ζ* = π/2 − α⊕. There
//   s² sin²ζ − c² cos²ζ = (s sin ζ − c cos ζ)(s sin ζ + c cos ζ) = sin(ζ − ζ*) cos(α⊕ − ζ),
// so ψ0 = atan2(√(sin(ζ − ζ*) cos(α⊕ − ζ)), c cos ζ), well conditioned next to ζ*.
// The ψ-integrals over [−ψ0, ψ0] vary like (ζ − ζ*)^(p+1/2) just beyond ζ*, so that piece is
// integrated in t with ζ = ζ* + (φ − ζ*) t² (analytic in t). Both ψ pieces have a constant sign
// of u, so every integrand is smooth.
Six sky_quadrature(double h, double alpha, int n) {
  const GaussLegendre gl(n);
  const double c = std::cos(alpha), s = std::sin(alpha);
  const double phi = std::atan2(h, std::sqrt((1.0 - h) * (1.0 + h)));
  const double zeta_star = kPi / 2 - alpha;
  Six g;
  // ψ-integrals of the six integrands at fixed ζ over [a, b], accumulated into in (u > 0) or out.
  auto ring = [&](double zeta, double weight, double a, double b, bool in) {
    const double sz = std::sin(zeta), cz = std::cos(zeta);
    const double fns = gl.integrate(a, b, [&](double psi) {
      const double u = c * cz - s * sz * std::cos(psi);
      return u * u;
    });
    const double fnd = gl.integrate(a, b, [&](double psi) { return std::abs(c * cz - s * sz * std::cos(psi)); });
    const double ft = gl.integrate(a, b, [&](double psi) {
      const double cp = std::cos(psi);
      return std::abs(c * cz - s * sz * cp) * (c * sz * cp + s * cz);
    });
    const double w = weight * sz;  // dΩ = sin ζ dζ dψ
    if (in) {
      g.fns_in += w * fns;
      g.fnd_in += w * fnd;
      g.ft_in += w * ft;
    } else {
      g.fns_out += w * fns;
      g.fnd_out += w * fnd;
      g.ft_out += w * ft;
    }
  };
  const double z1 = std::min(zeta_star, phi);
  if (z1 > 0) {
    // Whole rings lit on the in face.
    for (int i = 0; i < n; ++i) {
      const double zeta = 0.5 * z1 * (1 + gl.x[i]);
      ring(zeta, 0.5 * z1 * gl.w[i], 0.0, 2 * kPi, true);
    }
  }
  if (zeta_star < phi) {
    const double span = phi - zeta_star;
    for (int i = 0; i < n; ++i) {
      const double t = 0.5 * (1 + gl.x[i]);
      const double dz = span * t * t;
      const double zeta = zeta_star + dz;
      const double weight = 0.5 * gl.w[i] * 2 * span * t;  // dζ = 2 span t dt, dt = w/2
      const double rad = std::sin(dz) * std::cos(alpha - zeta);
      const double psi0 = std::atan2(std::sqrt(std::max(0.0, rad)), c * std::cos(zeta));
      ring(zeta, weight, -psi0, psi0, false);
      ring(zeta, weight, psi0, 2 * kPi - psi0, true);
    }
  }
  const double k_ns = 3 / (2 * kPi), k_nd = 1 / kPi, k_t = 1.5;
  g.fns_in *= k_ns;
  g.fns_out *= k_ns;
  g.fnd_in *= k_nd;
  g.fnd_out *= k_nd;
  g.ft_in *= k_t;
  g.ft_out *= k_t;
  return g;
}

// Reference 2, over the Earth's surface in central angle β ∈ [0, γm = acos H] × azimuth ψ
// (model.md §7 option 2), with the element geometry of §7: units of R = 1, sail at r = 1/H on ẑ,
// P = (sin β cos ψ, sin β sin ψ, cos β), l = r ẑ − P, cos ϑ = P̂·l̂ = (r cos β − 1)/l,
// dA = sin β dβ dψ, dΩ = cos ϑ dA/l²; the in face is lit where l̂·n̂_out > 0 and the sail plane
// cuts the ring β at cos ψ0 = (r − cos β) c/(sin β s) (§7).
// Near the surface the integrand peaks within ≈ h/R of the sub-sail point, far inside a cap of
// half-width ≈ √(2h/R), so β is not a good quadrature variable there. β is therefore graded
// through the view angle ζ of the element seen from the sail: sin(β + ζ) = r sin ζ, i.e.
// β = asin(r sin ζ) − ζ, and differentiating, cos(β + ζ)(dβ/dζ + 1) = r cos ζ, so
//   dβ/dζ = [cos ζ (r − cos β) + sin β sin ζ]/cos(β + ζ)     (both terms ≥ 0: no cancellation).
// The ring is first cut at β* = β(ζ*), ζ* = π/2 − α⊕, and the piece beyond uses ζ = ζ* + (φ − ζ*)
// t² (the cut area grows like (ζ − ζ*)^{1/2}). To keep the digits at 1 m altitude, β is not
// formed as the difference asin(r sin ζ) − ζ (β ≈ hζ there) but from
//   sin β = sin ζ [r cos ζ − cos(β + ζ)] = sin ζ (r² − 1)/(r cos ζ + cos(β + ζ)),
// and r − cos β = h + 2 sin²(β/2), r cos β − 1 = h − 2 r sin²(β/2), with h = r − 1.
Six surface_quadrature(double h_ratio, double alpha, int n) {
  const GaussLegendre gl(n);
  const double c = std::cos(alpha), s = std::sin(alpha);
  const double r = 1.0 / h_ratio;
  const double alt = (1.0 - h_ratio) / h_ratio;  // r − 1, exact enough from H
  const double phi = std::atan2(h_ratio, std::sqrt((1.0 - h_ratio) * (1.0 + h_ratio)));
  const double zeta_star = kPi / 2 - alpha;
  Six g;
  auto element = [&](double beta, double psi, double weight) {
    const double sb = std::sin(beta);
    const double sh2 = std::sin(0.5 * beta) * std::sin(0.5 * beta);
    const double px = sb * std::cos(psi), py = sb * std::sin(psi);
    const double lx = -px, ly = -py, lz = alt + 2.0 * sh2;  // l = r ẑ − P
    const double l = std::sqrt(lx * lx + ly * ly + lz * lz);
    const double cos_vartheta = (alt - 2.0 * r * sh2) / l;
    if (cos_vartheta <= 0) return;
    const double d_omega = cos_vartheta * sb / (l * l) * weight;
    const double ux = lx / l, uz = lz / l;
    const double u = ux * s + uz * c;    // l̂·n̂_out, n̂_out = (s, 0, c)
    const double ld = -ux * c + uz * s;  // l̂·d̂,     d̂ = (−c, 0, s)
    const double ct = std::abs(u);
    if (u > 0) {
      g.fns_in += ct * ct * d_omega;
      g.fnd_in += ct * d_omega;
      g.ft_in += ct * ld * d_omega;
    } else {
      g.fns_out += ct * ct * d_omega;
      g.fnd_out += ct * d_omega;
      g.ft_out += ct * ld * d_omega;
    }
  };
  // One ring at view angle ζ: β(ζ), weight dβ = (dβ/dζ) dζ, azimuth pieces [a, b].
  auto ring = [&](double zeta, double wzeta, bool split) {
    const double sz = std::sin(zeta), cz = std::cos(zeta);
    const double x = r * sz;                                             // sin(β + ζ)
    const double cbz = std::sqrt(std::max(0.0, (1.0 - x) * (1.0 + x)));  // cos(β + ζ)
    if (cbz <= 0.0) return;  // on the horizon (a ring of zero width when ζ* rounds onto φ)
    const double sb = sz * alt * (2.0 + alt) / (r * cz + cbz);  // sin β = sin((β + ζ) − ζ)
    const double beta = std::asin(sb);
    const double r_minus_cb = alt + 2.0 * std::sin(0.5 * beta) * std::sin(0.5 * beta);
    const double dbeta = (cz * r_minus_cb + sb * sz) / cbz;
    const double wbeta = wzeta * dbeta;
    auto psi_piece = [&](double a, double b) {
      for (int j = 0; j < n; ++j) {
        const double psi = 0.5 * (a + b) + 0.5 * (b - a) * gl.x[j];
        element(beta, psi, wbeta * 0.5 * (b - a) * gl.w[j]);
      }
    };
    if (!split) {
      psi_piece(0.0, 2 * kPi);
      return;
    }
    const double cos_psi0 = r_minus_cb * c / (sb * s);
    const double psi0 = std::acos(std::clamp(cos_psi0, -1.0, 1.0));
    psi_piece(-psi0, psi0);
    psi_piece(psi0, 2 * kPi - psi0);
  };
  const double z1 = std::min(zeta_star, phi);
  for (int i = 0; i < n && z1 > 0; ++i) ring(0.5 * z1 * (1 + gl.x[i]), 0.5 * z1 * gl.w[i], false);
  if (zeta_star < phi) {
    const double span = phi - zeta_star;
    for (int i = 0; i < n; ++i) {
      const double t = 0.5 * (1 + gl.x[i]);
      ring(zeta_star + span * t * t, gl.w[i] * span * t, true);
    }
  }
  g.fns_in *= 3 / (2 * kPi);
  g.fns_out *= 3 / (2 * kPi);
  g.fnd_in /= kPi;
  g.fnd_out /= kPi;
  g.ft_in *= 1.5;
  g.ft_out *= 1.5;
  return g;
}

// cos α⊕ as passed to the library: exactly 0 at α⊕ = 90° (std::cos(π/2) is 6e-17) and exactly 1
// at 0, so that those two cases are tested exactly.
double cos_pca(double alpha) { return alpha == kPi / 2 ? 0.0 : std::cos(alpha); }

double h_of_altitude(double altitude_m) { return kEarthRadius_m / (kEarthRadius_m + altitude_m); }

double max_abs_diff(const ViewFactors& f, const Six& g) {
  return std::max({std::abs(f.g_fns_in - g.fns_in), std::abs(f.g_fns_out - g.fns_out), std::abs(f.g_fnd_in - g.fnd_in),
                   std::abs(f.g_fnd_out - g.fnd_out), std::abs(f.g_ft_in - g.ft_in), std::abs(f.g_ft_out - g.ft_out)});
}

std::string describe(const ViewFactors& f, const Six& g) {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "closed: %.15f %.15f %.15f %.15f %.15f %.15f\nquad:   %.15f %.15f %.15f %.15f "
                "%.15f %.15f",
                f.g_fns_in, f.g_fns_out, f.g_fnd_in, f.g_fnd_out, f.g_ft_in, f.g_ft_out, g.fns_in, g.fns_out, g.fnd_in,
                g.fnd_out, g.ft_in, g.ft_out);
  return buf;
}

const std::vector<double> kAltitudes_m = {1.0, 10.0, 1e3, 1e5, 3e5, 715e3, 2e6, 1e7, 2e7, 35786e3, 1e8, 4e8};

std::vector<double> pca_grid(double h) {
  std::vector<double> a_deg = {0, 1e-4, 1, 5, 15, 25.95, 30, 45, 60, 75, 85, 89, 89.9, 89.999, 90};
  std::vector<double> out;
  for (double d : a_deg) out.push_back(d == 90 ? kPi / 2 : d * sailforce::kDegToRad);
  // Both sides of the case boundary α⊕ + φ = π/2, within 1e-12 rad.
  const double boundary = kPi / 2 - std::atan2(h, std::sqrt((1 - h) * (1 + h)));
  for (double e : {-1e-12, 0.0, 1e-12, -1e-6, 1e-6}) out.push_back(boundary + e);
  return out;
}

TEST(ViewFactors, MatchSkyQuadratureFromOneMetreToFourHundredThousandKilometres) {
  double worst = 0, worst_cs = 0;
  int cases = 0;
  for (double alt : kAltitudes_m) {
    const double h = h_of_altitude(alt);
    for (double alpha : pca_grid(h)) {
      if (alpha < 0 || alpha > kPi / 2) continue;
      const Six ref = sky_quadrature(h, alpha, 40);
      const ViewFactors f = sailforce::radiation::view_factors(h, cos_pca(alpha));
      const double err = max_abs_diff(f, ref);
      worst = std::max(worst, err);
      if (std::getenv("SAILFORCE_VERBOSE") && err > 1e-12)
        std::printf("  altitude %g m, PCA %.17g rad: %.3e\n", alt, alpha, err);
      ++cases;
      EXPECT_LE(err, 1e-9) << "altitude " << alt << " m, PCA " << alpha << " rad\n" << describe(f, ref);
      // With sin α⊕ given too (as spherical_prp() does from |r̂ × n̂|) the error stays at rounding
      // level even at α⊕ = 1.7e-6 rad, where cos α⊕ alone carries only ~1e-5 relative of sin α⊕.
      CapGeometry geo;
      geo.h = h;
      geo.k = std::sqrt((1 - h) * (1 + h));
      geo.c = cos_pca(alpha);
      geo.s = std::sin(alpha);
      const double err_cs = max_abs_diff(sailforce::radiation::view_factors(geo), ref);
      worst_cs = std::max(worst_cs, err_cs);
      EXPECT_LE(err_cs, 1e-12) << "altitude " << alt << " m, PCA " << alpha << " rad";
    }
  }
  std::printf(
      "[ sky quadrature ] %d cases, max |closed form - quadrature| = %.3e (cos form), "
      "%.3e (cos, sin form)\n",
      cases, worst, worst_cs);
}

TEST(ViewFactors, MatchCentralAngleSurfaceQuadrature) {
  double worst = 0;
  for (double alt : kAltitudes_m) {
    const double h = h_of_altitude(alt);
    for (double alpha : pca_grid(h)) {
      const Six ref = surface_quadrature(h, alpha, 48);
      const ViewFactors f = sailforce::radiation::view_factors(h, cos_pca(alpha));
      const double err = max_abs_diff(f, ref);
      worst = std::max(worst, err);
      if (std::getenv("SAILFORCE_VERBOSE") && err > 1e-12)
        std::printf("  altitude %g m, PCA %.17g rad: %.3e\n", alt, alpha, err);
      EXPECT_LE(err, 1e-9) << "altitude " << alt << " m, PCA " << alpha << " rad\n" << describe(f, ref);
    }
  }
  std::printf("[ surface quadrature ] max |closed form - quadrature| = %.3e\n", worst);
}

TEST(ViewFactors, QuadratureReferenceIsConverged) {
  // Each reference agrees with itself at doubled order, and the two agree with each other
  // (guards the references themselves).
  for (double alt : {1.0, 715e3, 4e8}) {
    const double h = h_of_altitude(alt);
    for (double alpha : {0.0, 0.3, 1.2, kPi / 2}) {
      const Six a = sky_quadrature(h, alpha, 40), b = sky_quadrature(h, alpha, 80);
      const Six c = surface_quadrature(h, alpha, 48), d = surface_quadrature(h, alpha, 96);
      for (const auto& [x, y] : {std::pair{a, b}, std::pair{c, d}, std::pair{a, c}}) {
        EXPECT_NEAR(x.fns_in, y.fns_in, 1e-12) << alt << " " << alpha;
        EXPECT_NEAR(x.fns_out, y.fns_out, 1e-12) << alt << " " << alpha;
        EXPECT_NEAR(x.fnd_in, y.fnd_in, 1e-12) << alt << " " << alpha;
        EXPECT_NEAR(x.fnd_out, y.fnd_out, 1e-12) << alt << " " << alpha;
        EXPECT_NEAR(x.ft_in, y.ft_in, 1e-12) << alt << " " << alpha;
        EXPECT_NEAR(x.ft_out, y.ft_out, 1e-12) << alt << " " << alpha;
      }
    }
  }
}

TEST(ViewFactors, AnchorValuesAt715Kilometres) {
  // model.md §4.7, H = 0.899198.
  const double h = 0.899198;
  const ViewFactors f45 = sailforce::radiation::view_factors(h, std::cos(kPi / 4));
  EXPECT_NEAR(f45.g_fns_in, 0.64615, 5e-6);
  EXPECT_NEAR(f45.g_fns_out, 0.00475, 5e-6);
  EXPECT_NEAR(f45.g_fnd_in, 0.58862, 5e-6);
  EXPECT_NEAR(f45.g_fnd_out, 0.01688, 5e-6);
  EXPECT_NEAR(f45.g_ft_in, 0.90681, 5e-6);
  EXPECT_NEAR(f45.g_ft_out, 0.07324, 5e-6);
  // α⊕ = 90°: model.md prints G_FNS = 0.19279, but the closed form and both quadratures above
  // give 0.1927846, i.e. 0.19278 to five decimals (a last-digit slip in model.md §4.7).
  const ViewFactors f90 = sailforce::radiation::view_factors(h, 0.0);
  EXPECT_NEAR(f90.g_fns_in, 0.1927846, 5e-7);
  EXPECT_NEAR(f90.g_fnd_in, 0.23061, 5e-6);
  EXPECT_NEAR(f90.g_ft_in, 0.72705, 5e-6);
}

TEST(ViewFactors, IdentitiesHoldInBothCases) {
  for (double alt : kAltitudes_m) {
    const double h = h_of_altitude(alt);
    for (double alpha : pca_grid(h)) {
      const double c = cos_pca(alpha);
      const ViewFactors f = sailforce::radiation::view_factors(h, c);
      // G_FND,in − G_FND,out = (1/π) ∫_cap l̂·n̂_out dΩ = (1/π) n̂_out·(π sin²φ r̂) = H² cos α⊕:
      // the cap is a disk of angular radius φ about r̂ on the sail's sky, ∫ l̂ dΩ = π sin²φ r̂.
      EXPECT_NEAR(f.g_fnd_in - f.g_fnd_out, h * h * c, 1e-14) << alt << " " << alpha;
      for (double g : {f.g_fns_in, f.g_fns_out, f.g_fnd_in, f.g_fnd_out, f.g_ft_in, f.g_ft_out}) {
        EXPECT_GE(g, 0.0);
        EXPECT_LE(g, 1.0);
      }
    }
    // Nadir: G_FNS,in(0) = 1 − (1 − H²)^{3/2}, nothing on the out face.
    const ViewFactors f0 = sailforce::radiation::view_factors(h, 1.0);
    EXPECT_NEAR(f0.g_fns_in, 1 - std::pow((1 - h) * (1 + h), 1.5), 1e-15);
    EXPECT_EQ(f0.g_fns_out, 0.0);
    EXPECT_EQ(f0.g_ft_in, 0.0);
    // Edge-on: the two faces see mirror halves of the cap.
    const ViewFactors f90 = sailforce::radiation::view_factors(h, 0.0);
    EXPECT_NEAR(f90.g_fns_in, f90.g_fns_out, 1e-15);
    EXPECT_NEAR(f90.g_fnd_in, f90.g_fnd_out, 1e-15);
    EXPECT_NEAR(f90.g_ft_in, f90.g_ft_out, 1e-15);
  }
}

TEST(ViewFactors, CasesAAndBJoinContinuouslyAtTheBoundary) {
  for (double alt : kAltitudes_m) {
    const double h = h_of_altitude(alt);
    // c = H exactly is case a; the next double below is case b.
    const ViewFactors a = sailforce::radiation::view_factors(h, h);
    const ViewFactors b = sailforce::radiation::view_factors(h, std::nextafter(h, 0.0));
    EXPECT_NEAR(a.g_fns_in, b.g_fns_in, 1e-14) << alt;
    EXPECT_NEAR(a.g_fnd_in, b.g_fnd_in, 1e-14) << alt;
    EXPECT_NEAR(a.g_ft_in, b.g_ft_in, 1e-14) << alt;
    EXPECT_NEAR(b.g_fns_out, 0.0, 1e-14) << alt;
    EXPECT_NEAR(b.g_fnd_out, 0.0, 1e-14) << alt;
    EXPECT_NEAR(b.g_ft_out, 0.0, 1e-14) << alt;
    // Slightly further inside case b the out factors grow like powers of (H − c), without
    // the sqrt(eps) noise an acos-based form gives there.
    const double c = h * (1 - 1e-9);
    const ViewFactors bb = sailforce::radiation::view_factors(h, c);
    EXPECT_LT(bb.g_fns_out, 1e-12) << alt;
    EXPECT_LT(bb.g_fnd_out, 1e-11) << alt;
  }
}

TEST(ViewFactors, SpecularFactorsEqualTheFullSet) {
  for (double alt : kAltitudes_m) {
    const double h = h_of_altitude(alt);
    for (double alpha : pca_grid(h)) {
      const ViewFactors f = sailforce::radiation::view_factors(h, cos_pca(alpha));
      const SpecularViewFactors g = sailforce::radiation::specular_view_factors(h, cos_pca(alpha));
      EXPECT_NEAR(f.g_fns_in, g.g_fns_in, 1e-15);
      EXPECT_NEAR(f.g_fns_out, g.g_fns_out, 1e-15);
    }
  }
}

TEST(ViewFactors, AccurateSinePcaKeepsTheTransversalFactorNearNadir) {
  // α⊕ = 1e-9 rad: cos α⊕ rounds to 1, so the (H, cos) form must report G_FT ≈ 0, while the
  // CapGeometry form with s given keeps G_FT,in = (3π/2) H² k s c (case a, Eq. 28).
  const double h = h_of_altitude(715e3);
  CapGeometry g;
  g.h = h;
  g.k = std::sqrt((1 - h) * (1 + h));
  g.s = 1e-9;
  g.c = std::sqrt(1 - g.s * g.s);
  const ViewFactors f = sailforce::radiation::view_factors(g);
  EXPECT_NEAR(f.g_ft_in / (1.5 * kPi * h * h * g.k * 1e-9), 1.0, 1e-12);
}

TEST(ViewFactors, FirstQuadrantAtan2MatchesLibm) {
  // The atan2 behind case b against std::atan2 (correctly rounded in practice): a dense scan of
  // angles at several scales, pairs straddling the reduction boundaries tan(π/8) and 1, and the
  // axes. Bound: 3e-16 absolute over [0, π/2], 3 ulp relative below π/8 (tiny angles).
  using sailforce::radiation::atan2_first_quadrant;
  double worst_abs = 0.0, worst_rel = 0.0;
  auto check = [&](double y, double x) {
    const double ref = std::atan2(y, x);
    const double got = atan2_first_quadrant(y, x);
    worst_abs = std::max(worst_abs, std::abs(got - ref));
    if (ref > 0.0 && ref < 0.39) worst_rel = std::max(worst_rel, std::abs(got - ref) / ref);
  };
  for (double scale : {1e-300, 1e-8, 1.0, 7.3e5, 1e300}) {
    for (int i = 0; i <= 200000; ++i) {
      const double th = 0.5 * kPi * (i + 0.41 * std::sin(1.0 * i)) / 200000.0;
      check(scale * std::sin(th), scale * std::cos(th));
    }
  }
  for (double t : {0.41421356237309503, 1.0, 2.4142135623730949}) {
    for (int u = -64; u <= 64; ++u) check(t + u * 1e-16 * t, 1.0);
  }
  for (double e : {1e-300, 1e-20, 1e-9, 1e-3}) {
    check(e, 1.0);
    check(1.0, e);
  }
  check(0.0, 1.0);
  check(1.0, 0.0);
  EXPECT_EQ(atan2_first_quadrant(0.0, 0.0), 0.0);
  EXPECT_EQ(atan2_first_quadrant(0.0, 2.0), 0.0);
  EXPECT_LE(worst_abs, 3e-16);
  EXPECT_LE(worst_rel, 3.0 * 1.1102230246251565e-16);
  std::printf("atan2_first_quadrant vs std::atan2: max abs %.3g, max rel below pi/8 %.3g\n", worst_abs, worst_rel);
}

}  // namespace
