// Accuracy against cost of the gridded-map PRP (sailforce::earth::gridded_prp) at 715 km on the
// shipped CERES maps: for each scheme, the worst and median relative error of |a| and of the
// vector a against a converged evaluation, over 210 grid geometries spanning the planetary cone
// angle α⊕ (0 … 179°, both faces towards the Earth, both sides of the edge-on boundary), the
// Sun–Earth–sail angle Ψ (cap lit, terminator across the cap, dark) and three sub-sail points,
// plus 90 random positions, attitudes and Sun directions; and the mean time per evaluation.
//
//   gridded_accuracy [data_dir]        (default: the source tree's share/)
//
// The reference is the cell scheme with every cell by 6-node Gauss pieces and 4 × 4 Gauss
// latitudes per row band; the program checks it against the halved rule (3 × 2, 4-node pieces)
// and against the ring scheme at 400 × 800, and prints both differences. The error is also split
// by α⊕ class (near 90°, where the two faces' forces nearly cancel and |a| is smallest, against
// the rest). Times are wall-clock means over the geometry set (which jumps across the globe, so
// map look-ups miss the cache; bench_gridded has an along-orbit case).
// GRIDDED_ACCURACY_SMOOTH=1 replaces the maps by smooth fields on the same grid (isolates the
// effect of the 1° map structure); GRIDDED_ACCURACY_VERBOSE=1 names the worst geometry.

#include <sailforce/constants.hpp>
#include <sailforce/earth/gridded_prp.hpp>
#include <sailforce/earth/maps.hpp>
#include <sailforce/radiation/optics.hpp>

#include <Eigen/Geometry>

#include "gridded_bench_support.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace {

using namespace sailforce;
using Eigen::Vector3d;

constexpr int kRandomGeometries = 90;

struct Geometry {
  Vector3d r_m, n_hat, sun_hat;
  double pca_deg, sun_angle_deg;
};

using gridded_bench::unit_at;

// Orthonormal pair ⊥ z.
void perp(const Vector3d& z, Vector3d& x, Vector3d& y) {
  x = (std::abs(z.z()) < 0.9 ? Vector3d::UnitZ() : Vector3d::UnitX()).cross(z).normalized();
  y = z.cross(x);
}

std::vector<Geometry> geometries() {
  std::vector<Geometry> g;
  const double r = kEarthRadius_m + 715e3;
  const double subs[3][2] = {{0.0, 0.0}, {45.0, 100.0}, {-70.0, -60.0}};
  for (const auto& sp : subs) {
    const Vector3d rh = unit_at(sp[0], sp[1]);
    Vector3d x, y;
    perp(rh, x, y);
    // α⊕ > 90° is the back face towards the Earth (n̂·r̂ < 0).
    // 25.9°/26.0° and 154.0°/154.1° straddle the edge-on boundary α⊕ + φ = π/2 (φ = 64.05°).
    for (double pca : {0.0, 1.0, 20.0, 25.9, 26.0, 45.0, 70.0, 89.0, 90.0, 110.0, 150.0, 154.0, 154.1, 179.0}) {
      const double p = pca * kDegToRad;
      const Vector3d n = std::cos(p) * rh + std::sin(p) * (0.6 * x + 0.8 * y);
      for (double psi : {20.0, 80.0, 90.0, 100.0, 125.0}) {
        const double q = psi * kDegToRad;
        const Vector3d sun = std::cos(q) * rh + std::sin(q) * x;  // Sun azimuth ≠ n̂ azimuth
        g.push_back({r * rh, n.normalized(), sun, pca, psi});
      }
    }
  }
  // Random positions, attitudes and Sun directions (fixed seed): the attitudes where the sail
  // plane's trace runs nearly along a latitude line where the kernel is large, which the grid
  // above does not sample.
  std::mt19937_64 rng(2024);
  std::normal_distribution<double> nd;
  const auto draw = [&]() { return gridded_bench::random_unit(rng, nd); };
  for (int i = 0; i < kRandomGeometries; ++i) {
    const Vector3d rh = draw(), n = draw(), sun = draw();
    const double pca = std::acos(std::clamp(n.dot(rh), -1.0, 1.0)) / kDegToRad;
    const double psi = std::acos(std::clamp(sun.dot(rh), -1.0, 1.0)) / kDegToRad;
    g.push_back({r * rh, n, sun, pca, psi});
  }
  return g;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string data = argc > 1 ? argv[1] : std::string(SAILFORCE_SOURCE_DIR) + "/share";
  earth::EarthMap olr = earth::EarthMap::load(data + "/" + earth::kShippedOlrMap);
  earth::EarthMap alb = earth::EarthMap::load(data + "/" + earth::kShippedAlbedoMap);
  if (std::getenv("GRIDDED_ACCURACY_SMOOTH")) {  // smooth synthetic fields on the same grid
    std::vector<double> vo, va;
    for (int m = 0; m < 12; ++m)
      for (int i = 0; i < 180; ++i)
        for (int j = 0; j < 360; ++j) {
          const double la = (-89.5 + i) * kDegToRad, lo = (-179.5 + j) * kDegToRad;
          vo.push_back(240 + 40 * std::cos(2 * la) + 15 * std::sin(la) * std::cos(lo - 0.5));
          va.push_back(0.3 + 0.2 * std::sin(la) * std::sin(la) + 0.05 * std::cos(3 * lo) * std::cos(la));
        }
    olr = earth::EarthMap(olr.header(), vo);
    alb = earth::EarthMap(alb.header(), va);
  }
  const earth::PairedMonthMap polr(olr, earth::SpatialInterpolation::kBilinear);
  const earth::PairedMonthMap palb(alb, earth::SpatialInterpolation::kBilinear);
  const earth::InterleavedMonthMaps both(polr, palb);  // what prp.gridded's rings read
  const radiation::SailResponse resp = radiation::sail_response(radiation::optical_preset("acs3"));
  const double a_c = 4.5e-5;

  // 2023-01-15T00:00 UTC: between the December and January month centres.
  const double t_utc_s = 727012800.0;
  const earth::MonthBlend blend =
      earth::month_blend(earth::fractional_month_from_utc_seconds(t_utc_s), 12, earth::TimeInterpolation::kLinear);
  const std::vector<Geometry> geo = geometries();
  auto eval = [&](const Geometry& g, const earth::GriddedQuadrature& q) {
    earth::GriddedExitance ex;
    ex.olr = &polr;
    ex.olr_blend = blend;
    ex.albedo = &palb;
    ex.albedo_blend = blend;
    if (earth::InterleavedMonthMaps::faster_here()) ex.interleaved = &both;
    ex.sun_hat_gcrf = g.sun_hat;
    return earth::gridded_prp(g.r_m, g.n_hat, resp, a_c, ex, q);
  };

  // The converged reference: the cell scheme with every cell by 6-node Gauss pieces and 4 × 4
  // Gauss latitudes per row band; the refinement check halves that (3 × 2, 4-node pieces), and the
  // ring scheme at 400 × 800 is an independent check of both.
  const earth::GriddedQuadrature qref({16, 32}, earth::GriddedScheme::kCells, {4, 4, 6, false});
  const earth::GriddedQuadrature qchk({16, 32}, earth::GriddedScheme::kCells, {3, 2, 4, false});
  const earth::GriddedQuadrature qring({400, 800});
  std::vector<Vector3d> ref;
  double ref_check = 0.0, ring_check = 0.0;
  for (const Geometry& g : geo) {
    ref.push_back(eval(g, qref).acceleration_mps2);
    ref_check = std::max(ref_check, (eval(g, qchk).acceleration_mps2 - ref.back()).norm() / ref.back().norm());
    ring_check = std::max(ring_check, (eval(g, qring).acceleration_mps2 - ref.back()).norm() / ref.back().norm());
  }
  std::printf(
      "# %zu geometries at 715 km (a grid: alpha_pca 0..179 deg incl. both sides of alpha+phi = 90 deg,\n"
      "# Sun angle 20..125 deg, 3 sub-sail points; and %d random positions, attitudes, Sun directions),\n"
      "# %s, bilinear, linear in time;\n",
      geo.size(), kRandomGeometries,
      std::getenv("GRIDDED_ACCURACY_SMOOTH") ? "smooth synthetic fields" : "CERES OLR + albedo");
  std::printf(
      "# reference: cells, all Gauss (lat 4 x 4, pieces 6); max |a(lat 3 x 2, pieces 4) - a_ref|/|a_ref|"
      " = %.2e;\n# max |a(rings 400 x 800) - a_ref|/|a_ref| = %.2e\n",
      ref_check, ring_check);
  std::printf("%-22s %9s %12s %12s %14s %12s %10s\n", "scheme", "elements", "max_err|a|", "median|a|", "max|a|,pca!~90",
              "max_err_vec", "us/eval");
  struct Row {
    const char* name;
    earth::GriddedQuadrature q;
  };
  std::vector<Row> rows;
  const int res[][2] = {{8, 16}, {12, 24}, {16, 32}, {24, 48}, {32, 64}, {64, 128}};
  static char names[6][32];
  for (int i = 0; i < 6; ++i) {
    std::snprintf(names[i], sizeof names[i], "rings %d x %d", res[i][0], res[i][1]);
    rows.push_back({names[i], earth::GriddedQuadrature({res[i][0], res[i][1]})});
  }
  rows.push_back({"cells (default)", earth::GriddedQuadrature({16, 32}, earth::GriddedScheme::kCells)});
  earth::GriddedCellRule plain;  // lat_order Gauss latitudes in every row band
  plain.special_rows = 0;
  plain.shallow_slope = 0.0;
  rows.push_back({"cells, lat_order only", earth::GriddedQuadrature({16, 32}, earth::GriddedScheme::kCells, plain)});
  for (const Row& row : rows) {
    const earth::GriddedQuadrature& q = row.q;
    std::vector<double> err_mag;
    double err_vec = 0.0, err_not90 = 0.0;
    std::size_t worst = 0;
    long elements = 0;
    for (std::size_t i = 0; i < geo.size(); ++i) {
      const earth::GriddedPrp p = eval(geo[i], q);
      // A non-finite result counts as an infinite error (std::max and std::sort would drop a NaN).
      const double em = std::abs(p.acceleration_mps2.norm() - ref[i].norm()) / ref[i].norm();
      err_mag.push_back(std::isfinite(em) ? em : std::numeric_limits<double>::infinity());
      if (std::abs(geo[i].pca_deg - 90.0) > 5.0) err_not90 = std::max(err_not90, err_mag.back());
      double ev = (p.acceleration_mps2 - ref[i]).norm() / ref[i].norm();
      if (!std::isfinite(ev)) ev = std::numeric_limits<double>::infinity();
      if (ev > err_vec) worst = i;
      err_vec = std::max(err_vec, ev);
      elements += p.elements;
    }
    // Timing: repeat the whole set until ≥ 0.2 s.
    int reps = 0;
    double sink = 0.0;
    const auto t0 = std::chrono::steady_clock::now();
    double dt = 0.0;
    do {
      for (const Geometry& g : geo) sink += eval(g, q).acceleration_mps2.x();
      ++reps;
      dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    } while (dt < 0.2);
    std::sort(err_mag.begin(), err_mag.end());
    if (std::getenv("GRIDDED_ACCURACY_VERBOSE"))
      std::printf("  worst: geometry %zu (%s), pca %.1f deg, Sun angle %.0f deg\n", worst,
                  worst < geo.size() - kRandomGeometries ? "grid" : "random", geo[worst].pca_deg,
                  geo[worst].sun_angle_deg);
    std::printf("%-22s %9ld %12.2e %12.2e %14.2e %12.2e %10.2f%s\n", row.name, elements / static_cast<long>(geo.size()),
                err_mag.back(), err_mag[err_mag.size() / 2], err_not90, err_vec,
                1e6 * dt / (reps * static_cast<double>(geo.size())), sink == 0.123 ? " " : "");
  }
  return 0;
}
