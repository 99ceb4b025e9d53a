// State-independent parts of the gridded PRP: the month-paired float maps and the Gauss rules
// of the ring quadrature.
#include <sailforce/earth/gridded_prp.hpp>

#include "gauss.hpp"
#include "gridded_cells_line.hpp"
#include "gridded_map_lookup.hpp"
#include "gridded_ring_values.hpp"

#include <array>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace sailforce::earth {
namespace {

// Gauss–Legendre rule of order n on [0, 1]: the [−1, 1] rule mapped by t = (1 + x)/2.
GriddedQuadrature::Rule gauss_rule_01(int n) {
  GriddedQuadrature::Rule r;
  r.t.assign(n, 0.5);
  r.w.assign(n, 1.0);
  if (n == 1) return r;
  detail::gauss_legendre(n, r.t.data(), r.w.data());
  for (int i = 0; i < n; ++i) {
    r.t[i] = 0.5 * (1.0 + r.t[i]);
    r.w[i] *= 0.5;
  }
  return r;
}

}  // namespace

PairedMonthMap::PairedMonthMap(const EarthMap& map, SpatialInterpolation space, bool cell_weights)
    : nlat_(map.nlat()),
      nlon_(map.nlon()),
      nmonths_(map.nmonths()),
      cells_(static_cast<long>(map.nlat()) * map.nlon()),
      lat0_deg_(map.header().lat0_deg),
      lon0_deg_(map.header().lon0_deg),
      inv_dlat_(1.0 / map.header().dlat_deg),
      inv_dlon_(1.0 / map.header().dlon_deg),
      space_(space),
      data_(static_cast<std::size_t>(2 * cells_ * nmonths_)) {
  for (int m = 0; m < nmonths_; ++m) {
    const double* v0 = map.month_data(m);
    const double* v1 = map.month_data((m + 1) % nmonths_);
    float* out = data_.data() + 2 * cells_ * m;
    for (long k = 0; k < cells_; ++k) {
      out[2 * k] = static_cast<float>(v0[k]);
      out[2 * k + 1] = static_cast<float>(v1[k]);
    }
  }
  col_cos_.resize(nlon_ + kColumnTail);
  col_sin_.resize(nlon_ + kColumnTail);
  for (int j = 0; j < nlon_ + kColumnTail; ++j) {
    const double lon = (lon0_deg_ + (j % nlon_) * map.header().dlon_deg) * kDegToRad;
    col_cos_[j] = std::cos(lon);
    col_sin_[j] = std::sin(lon);
  }
  // The cell scheme's node weights along a line (gridded_cells_line.cpp): each row filtered in
  // longitude (periodic) by the 6th-order stencil of the node's hat or cell.
  if (!cell_weights) return;
  const std::array<double, 3>& s6 =
      space_ == SpatialInterpolation::kBilinear ? detail::kTentStencil6 : detail::kBoxStencil6;
  lon_f_.assign(data_.size(), 0.0f);
  for (long row = 0; row < static_cast<long>(nmonths_) * nlat_; ++row) {
    const float* v = data_.data() + 2L * nlon_ * row;
    float* out = lon_f_.data() + 2L * nlon_ * row;
    for (int j = 0; j < nlon_; ++j)
      for (int h = 0; h < 2; ++h) {
        double acc = s6[0] * v[2 * j + h];
        for (int o = 1; o <= 2; ++o)
          acc += s6[o] * (static_cast<double>(v[2 * ((j + o) % nlon_) + h]) + v[2 * ((j - o + 2 * nlon_) % nlon_) + h]);
        out[2 * j + h] = static_cast<float>(acc);
      }
  }
}

double PairedMonthMap::value(double lat_deg, double lon_deg, const MonthBlend& blend) const {
  if (blend.month0 < 0 || blend.month0 >= nmonths_ ||
      (blend.weight1 > 0.0 && blend.month1 != (blend.month0 + 1) % nmonths_))
    throw std::out_of_range("PairedMonthMap: month pair not stored");
  return detail::MapLookup(*this, blend)(lat_deg, lon_deg);
}

bool InterleavedMonthMaps::compatible(const PairedMonthMap& olr, const PairedMonthMap& albedo) {
  const detail::MapLookup o(olr, {}), a(albedo, {});
  return olr.nmonths() == albedo.nmonths() && o.same_grid(a) && o.bilinear && a.bilinear;
}

bool InterleavedMonthMaps::faster_here() { return detail::interleaved_kernel_available(); }

InterleavedMonthMaps::InterleavedMonthMaps(const PairedMonthMap& olr, const PairedMonthMap& albedo)
    : olr_(&olr), albedo_(&albedo), stride_(olr.nlon() + 1), cells_(static_cast<long>(olr.nlat()) * stride_) {
  if (!compatible(olr, albedo))
    throw std::invalid_argument("gridded PRP: maps to interleave need one grid, one month count, bilinear both");
  const int nlat = olr.nlat(), nlon = olr.nlon();
  data_.resize(static_cast<std::size_t>(4 * cells_ * olr.nmonths()));
  for (int m = 0; m < olr.nmonths(); ++m) {
    const float *o = olr.pair_data(m), *a = albedo.pair_data(m);
    float* out = data_.data() + 4 * cells_ * m;
    for (int i = 0; i < nlat; ++i)
      for (int j = 0; j <= nlon; ++j) {
        const long src = 2 * (static_cast<long>(i) * nlon + (j == nlon ? 0 : j));
        float* q = out + 4 * (static_cast<long>(i) * stride_ + j);
        q[0] = o[src];
        q[1] = o[src + 1];
        q[2] = a[src];
        q[3] = a[src + 1];
      }
  }
}

GriddedQuadrature::GriddedQuadrature(GriddedResolution resolution, GriddedScheme scheme, GriddedCellRule cells)
    : res_(resolution), scheme_(scheme), cells_(cells) {
  if (cells_.lat_order < 1 || cells_.lat_order > 8 || cells_.piece_order < 1 || cells_.piece_order > 8 ||
      cells_.lat_split < 1 || cells_.lat_split > 16 || cells_.special_order < 1 || cells_.special_order > 8 ||
      cells_.special_rows < 0 || cells_.special_rows > 90 || !std::isfinite(cells_.shallow_slope) ||
      cells_.shallow_slope < 0.0)
    throw std::invalid_argument(
        "gridded PRP: cell rule orders must be in [1, 8], the split in [1, 16], the special rows in [0, 90], the "
        "shallow slope finite and >= 0");
  cell_lat_ = gauss_rule_01(cells_.lat_order);
  cell_piece_ = gauss_rule_01(cells_.piece_order);
  // Never fewer latitudes in the hard bands than in the others.
  cell_special_ = gauss_rule_01(std::max(cells_.lat_order, cells_.special_order));
  if (res_.n_beta < 1 || res_.n_beta > kMaxBetaNodes || res_.n_psi < 3 || res_.n_psi > kMaxPsiNodes)
    throw std::invalid_argument("gridded PRP: n_beta must be in [1, " + std::to_string(kMaxBetaNodes) +
                                "], n_psi in [3, " + std::to_string(kMaxPsiNodes) + "]");
  const int max_order = std::max({res_.n_beta, res_.n_psi, kMinNodesPerPiece});
  // Every order up to 32, then steps of 12.5 %: few rules to precompute for fine grids, at most
  // 12.5 % more nodes than asked on a piece.
  std::vector<int> orders;
  for (int n = 1; n <= std::min(32, max_order); ++n) orders.push_back(n);
  while (orders.back() < max_order) orders.push_back(std::min(max_order, (orders.back() * 9 + 7) / 8));
  ladder_index_.assign(max_order + 1, 0);
  for (int n = 0, i = 0; n <= max_order; ++n) {
    while (orders[i] < n) ++i;
    ladder_index_[n] = i;
  }
  for (int n : orders) rules_.push_back(gauss_rule_01(n));
  ring_cos_.resize(res_.n_psi);
  ring_sin_.resize(res_.n_psi);
  for (int j = 0; j < res_.n_psi; ++j) {
    ring_cos_[j] = std::cos(kTwoPi * j / res_.n_psi);
    ring_sin_[j] = std::sin(kTwoPi * j / res_.n_psi);
  }
}

}  // namespace sailforce::earth
