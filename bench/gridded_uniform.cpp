// Uniform-Earth error of a gridded-PRP scheme against Eq. 18 (radiation::spherical_prp) by
// geometry class, on a uniform 1° OLR map at 715 km (random positions and attitudes; the sail
// within 6° of a pole; caps whose edge passes near a pole) and from 300 to 5000 km; the error is
// relative to |a|, or to 1e-3 of the nadir value where the faces nearly cancel (as in
// tests/prp_gridded). V=1 lists the geometries above 1e-6.
//
//   gridded_uniform [rings|cells|cells-plain] (default cells; cells-plain: lat_order Gauss
//                                             latitudes in every row band, special_rows = 0, shallow_slope = 0)
//   SPECIAL_ROWS=k SPECIAL_ORDER=n SHALLOW=s gridded_uniform cells   the cell rule's special_rows,
//                                             special_order, shallow_slope (also LAT_ORDER, LAT_SPLIT,
//                                             PIECE_ORDER, STENCIL, HORIZON_ENDS, KINK_ENDS)
//   GRIDDED_ORBIT=<stride> gridded_uniform …  the bench_gridded orbit on the shipped maps instead,
//                                             every stride-th of 4096 states (a fixed workload
//                                             for callgrind: valgrind --tool=callgrind
//                                             --toggle-collect='*gridded_prp_*' …)

#include <sailforce/constants.hpp>
#include <sailforce/earth/gridded_prp.hpp>
#include <sailforce/earth/maps.hpp>
#include <sailforce/radiation/optics.hpp>
#include <sailforce/radiation/spherical_prp.hpp>

#include <Eigen/Geometry>

#include "gridded_bench_support.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

namespace {

using namespace sailforce;
using Eigen::Vector3d;

using gridded_bench::unit_at;

// The bench_gridded orbit on the shipped maps, every stride-th of 4096 states; prints the mean
// elements and a checksum of |a|.
int orbit_mode(const earth::GriddedQuadrature& q, int stride) {
  const std::string dir = std::string(SAILFORCE_SOURCE_DIR) + "/share";
  const earth::EarthMap olr = earth::EarthMap::load(dir + "/" + earth::kShippedOlrMap);
  const earth::EarthMap alb = earth::EarthMap::load(dir + "/" + earth::kShippedAlbedoMap);
  const earth::PairedMonthMap polr(olr, earth::SpatialInterpolation::kBilinear),
      palb(alb, earth::SpatialInterpolation::kBilinear);
  earth::GriddedExitance ex;
  ex.olr = &polr;
  ex.albedo = &palb;
  ex.olr_blend = ex.albedo_blend =
      earth::month_blend(earth::fractional_month_from_utc_seconds(727012800.0), 12, earth::TimeInterpolation::kLinear);
  const radiation::SailResponse resp = radiation::sail_response(radiation::optical_preset("acs3"));
  const gridded_bench::Orbit orbit = gridded_bench::bench_orbit(4096);
  ex.sun_hat_gcrf = orbit.sun_hat;
  double sum = 0;
  long el = 0;
  int n = 0;
  for (std::size_t i = 0; i < orbit.r_m.size(); i += static_cast<std::size_t>(stride)) {
    const earth::GriddedPrp p = earth::gridded_prp(orbit.r_m[i], orbit.n_hat[i], resp, 4.5e-5, ex, q);
    sum += p.acceleration_mps2.norm();
    el += p.elements;
    ++n;
  }
  std::printf("orbit: %d evals, mean elements %.0f, checksum %.12e\n", n, double(el) / n, sum);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string scheme = argc > 1 ? argv[1] : "cells";
  earth::GriddedCellRule rule;
  if (scheme == "cells-plain") {  // lat_order everywhere
    rule.special_rows = 0;
    rule.shallow_slope = 0.0;
  }
  if (const char* v = std::getenv("SPECIAL_ROWS")) rule.special_rows = std::atoi(v);
  if (const char* v = std::getenv("SPECIAL_ORDER")) rule.special_order = std::atoi(v);
  if (const char* v = std::getenv("SHALLOW")) rule.shallow_slope = std::atof(v);
  if (const char* v = std::getenv("LAT_ORDER")) rule.lat_order = std::atoi(v);
  if (const char* v = std::getenv("LAT_SPLIT")) rule.lat_split = std::atoi(v);
  if (const char* v = std::getenv("PIECE_ORDER")) rule.piece_order = std::atoi(v);
  if (const char* v = std::getenv("STENCIL")) rule.stencil = std::atoi(v) != 0;
  if (const char* v = std::getenv("HORIZON_ENDS")) rule.horizon_ends = std::atoi(v) != 0;
  if (const char* v = std::getenv("KINK_ENDS")) rule.kink_ends = std::atoi(v) != 0;
  const earth::GriddedQuadrature q(
      {16, 32}, scheme == "rings" ? earth::GriddedScheme::kRings : earth::GriddedScheme::kCells, rule);
  if (const char* o = std::getenv("GRIDDED_ORBIT")) return orbit_mode(q, std::max(1, std::atoi(o)));
  std::vector<double> v(180 * 360, 237.5);
  const earth::EarthMap olr(earth::global_grid_header("olr", "W/m^2", 180, 360, 1), v);
  const earth::PairedMonthMap polr(olr, earth::SpatialInterpolation::kBilinear);
  earth::GriddedExitance ex;
  ex.olr = &polr;
  const radiation::SailResponse resp = radiation::sail_response(radiation::optical_preset("acs3"));
  const double r715 = kEarthRadius_m + 715e3, kAc = 4.5e-5;
  std::mt19937_64 rng(11);
  std::normal_distribution<double> g;
  double worst[4] = {};
  const char* cls[4] = {"random", "polar<6", "pole-edge", "alt"};
  const bool verbose = std::getenv("V") != nullptr;
  auto check = [&](int c, const Vector3d& r, const Vector3d& n) {
    const Vector3d a = earth::gridded_prp(r, n, resp, kAc, ex, q).acceleration_mps2;
    const Vector3d b = radiation::spherical_prp(r, n, resp, 237.5, kAc).acceleration_mps2;
    const double nadir = radiation::spherical_prp(r, r.normalized(), resp, 237.5, kAc).acceleration_mps2.norm();
    const double e = (a - b).norm() / std::max(b.norm(), 1e-3 * nadir);
    if (verbose && e > 1e-6) {
      const Vector3d rh = r.normalized();
      std::printf("  %s e=%.2e lat %.2f alt %.0f km pca %.1f  GEOMETRY=\"%.17g %.17g %.17g %.17g %.17g %.17g\"\n",
                  cls[c], e, std::asin(rh.z()) / kDegToRad, (r.norm() - kEarthRadius_m) / 1e3,
                  std::acos(std::abs(n.dot(rh))) / kDegToRad, r.x(), r.y(), r.z(), n.x(), n.y(), n.z());
    }
    if (!(e <= worst[c])) worst[c] = e;  // a NaN stays (std::max would drop it)
  };
  const auto draw = [&]() { return gridded_bench::random_unit(rng, g); };
  if (const char* one = std::getenv("GEOMETRY")) {  // "rx ry rz nx ny nz" [m, 1]: that one only
    double v[6] = {};
    if (std::sscanf(one, "%lf %lf %lf %lf %lf %lf", v, v + 1, v + 2, v + 3, v + 4, v + 5) != 6) return 2;
    check(0, Vector3d(v[0], v[1], v[2]), Vector3d(v[3], v[4], v[5]).normalized());
    std::printf("error %.3e\n", worst[0]);
    return 0;
  }
  for (int i = 0; i < 200; ++i) {
    const Vector3d n = draw();
    check(0, r715 * draw(), n);
  }
  for (double lat : {84.0, 86.0, 88.0, 89.0, 89.7, 90.0, -85.0, -89.5})
    for (double dn : {-30.0, 0.0, 45.0, 100.0}) check(1, r715 * unit_at(lat, 10), unit_at(lat - 30 + dn, 40 + dn));
  // Caps whose edge passes near a pole: sub-sail latitude 90° − γm + δ.
  const double gam = std::acos(kEarthRadius_m / r715) / kDegToRad;
  for (double d : {-3.0, -1.0, -0.3, 0.0, 0.3, 1.0, 3.0, 8.0, 12.0})
    for (int k = 0; k < 4; ++k) check(2, r715 * unit_at(90 - gam + d, 10 + 30 * k), draw());
  std::uniform_real_distribution<double> alt(300e3, 5000e3);
  for (int i = 0; i < 100; ++i) {
    const Vector3d n = draw(), u = draw();
    check(3, (kEarthRadius_m + alt(rng)) * u, n);
  }
  for (int c = 0; c < 4; ++c) std::printf("%-10s %.2e\n", cls[c], worst[c]);
  return 0;
}
