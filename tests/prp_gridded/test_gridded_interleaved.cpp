// The ring quadrature's look-up of the interleaved OLR + albedo store (InterleavedMonthMaps, the
// private gridded_ring_values.hpp): the AVX2 kernel against MapLookup, the
// scalar bilinear look-up of each map on its own (EarthMap's index rules), at random points, on
// the seam, at the poles and for every batch length (the AVX2 kernel's last group of four);
// which map pairs can be interleaved.

#include "gridded_ring_values.hpp"

#include <sailforce/earth/gridded_prp.hpp>

#include <gtest/gtest.h>

#include "gridded_map_lookup.hpp"
#include "gridded_test_support.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

namespace {

using namespace sailforce;
using namespace sailforce::earth;
using gridded_test::make_map;

// Values on the shipped maps' quantisation steps (2^-7 W/m², 2^-15), which float holds exactly.
EarthMap olr_map(int nlat, int nlon) {
  return make_map("olr", nlat, nlon, 12, [](int m, double la, double lo) {
    return std::ldexp(std::round((230 + 40 * std::cos(2 * la * kDegToRad) + 25 * std::sin(3 * lo * kDegToRad) + 4 * m +
                                  7 * std::sin(la * lo)) *
                                 128),
                      -7);
  });
}
EarthMap albedo_map(int nlat, int nlon) {
  return make_map("albedo", nlat, nlon, 12, [](int m, double la, double lo) {
    return std::ldexp(std::round((0.3 + 0.2 * std::sin(la * kDegToRad) * std::cos(lo * kDegToRad) + 0.01 * m +
                                  0.05 * std::cos(0.7 * la * lo)) *
                                 32768),
                      -15);
  });
}

// The cell of a point written out from the grid convention (maps.hpp): rows clamped at the outer
// centres, columns wrapped, the interleaved rows nlon + 1 cells long.
void put_cell(const PairedMonthMap& m, int stride, int i, double lat_deg, double lon_deg, detail::CellBatch& c) {
  const double fr = std::clamp((lat_deg - m.lat0_deg()) * m.inv_dlat_deg(), 0.0, m.nlat() - 1.0);
  const int r0 = std::min(static_cast<int>(fr), m.nlat() - 2);
  double fc = std::fmod((lon_deg - m.lon0_deg()) * m.inv_dlon_deg(), m.nlon());
  if (fc < 0) fc += m.nlon();
  const int c0 = std::min(static_cast<int>(fc), m.nlon() - 1);
  c.k[i] = r0 * stride + c0;
  c.wr[i] = fr - r0;
  c.wc[i] = fc - c0;
}

struct Points {
  std::vector<double> lat, lon;
};

// Random points, and the hard ones: both poles, the outer row centres, the seam from both sides.
Points points(std::mt19937_64& rng, int n) {
  std::uniform_real_distribution<double> la(-90, 90), lo(-180, 180);
  Points p;
  for (double a : {-90.0, -89.5, 89.5, 90.0, 0.0})
    for (double b : {-180.0, -179.999, -179.5, 179.5, 179.75, 179.999999, 180.0}) {
      p.lat.push_back(a);
      p.lon.push_back(b);
    }
  while (static_cast<int>(p.lat.size()) < n) {
    p.lat.push_back(la(rng));
    p.lon.push_back(lo(rng));
  }
  return p;
}

TEST(GriddedInterleaved, Avx2LookUpMatchesEachMapsBilinearValue) {
  if (!detail::interleaved_kernel_available()) GTEST_SKIP() << "this CPU or build has no AVX2 + FMA kernel";
  const EarthMap olr = olr_map(180, 360), alb = albedo_map(180, 360);
  const PairedMonthMap po(olr, SpatialInterpolation::kBilinear, false), pa(alb, SpatialInterpolation::kBilinear, false);
  const InterleavedMonthMaps both(po, pa);
  std::mt19937_64 rng(11);
  const Points p = points(rng, 4000);
  // Different month weights for the two maps, and the December → January pair.
  for (const auto& [month0, w_ir, w_alb] : {std::tuple{3, 0.37, 0.81}, std::tuple{11, 0.9, 0.05}}) {
    const MonthBlend bo{month0, (month0 + 1) % 12, w_ir}, ba{month0, (month0 + 1) % 12, w_alb};
    const detail::MapLookup lo(po, bo), la(pa, ba);
    for (std::size_t start = 0; start + detail::kBatch <= p.lat.size(); start += detail::kBatch) {
      const int n = 1 + static_cast<int>(start / detail::kBatch) % detail::kBatch;  // every batch length
      // Entries past n hold an index far outside the grid: a kernel that read them would fault.
      detail::CellBatch c;
      std::fill_n(c.k, detail::kBatch, 1 << 28);
      std::fill_n(c.wr, detail::kBatch, std::nan(""));
      std::fill_n(c.wc, detail::kBatch, std::nan(""));
      for (int i = 0; i < n; ++i) put_cell(po, both.row_stride(), i, p.lat[start + i], p.lon[start + i], c);
      alignas(64) double v_ir[detail::kBatch], v_alb[detail::kBatch];
      detail::bilinear_values_interleaved(both.quad_data(month0), both.row_stride(), w_ir, w_alb, c, n, v_ir, v_alb);
      for (int i = 0; i < n; ++i) {
        const double la_deg = p.lat[start + i], lo_deg = p.lon[start + i];
        ASSERT_NEAR(v_ir[i], lo(la_deg, lo_deg), 1e-11) << "OLR at " << la_deg << ", " << lo_deg;
        ASSERT_NEAR(v_alb[i], la(la_deg, lo_deg), 1e-14) << "albedo at " << la_deg << ", " << lo_deg;
      }
    }
  }
}

TEST(GriddedInterleaved, OnlyBilinearMapsOnOneGridInterleave) {
  const EarthMap olr = olr_map(18, 36), alb = albedo_map(18, 36), coarse = albedo_map(9, 18);
  const PairedMonthMap po(olr, SpatialInterpolation::kBilinear), pa(alb, SpatialInterpolation::kBilinear);
  const PairedMonthMap pn(alb, SpatialInterpolation::kNearest), pc(coarse, SpatialInterpolation::kBilinear);
  EXPECT_TRUE(InterleavedMonthMaps::compatible(po, pa));
  EXPECT_FALSE(InterleavedMonthMaps::compatible(po, pn));
  EXPECT_FALSE(InterleavedMonthMaps::compatible(po, pc));
  EXPECT_THROW(InterleavedMonthMaps(po, pn), std::invalid_argument);
  const InterleavedMonthMaps both(po, pa);
  EXPECT_TRUE(both.holds(&po, &pa));
  EXPECT_FALSE(both.holds(&pa, &po));
  EXPECT_FALSE(both.holds(&po, nullptr));
  EXPECT_EQ(both.row_stride(), 37);
  EXPECT_EQ(InterleavedMonthMaps::faster_here(), detail::interleaved_kernel_available());
}

}  // namespace
