// The cell scheme of the gridded PRP (GriddedScheme::kCells).
//
// The interpolated map is bilinear in (latitude, longitude) inside each map cell and has a kink at
// every cell edge; the rest of the integrand (dΩ/dA, the two-sided response, the lit fraction) is
// smooth on the scale of the cap, except where the horizon, the sail plane (l̂·n̂ = 0, the lit face
// changes) and the terminator (cos ζ = 0) cross. So the cap is integrated on the map's own grid:
//  - in latitude, row band by row band (between row centres for bilinear maps, across a row for
//    cell means; the polar half rows too), each split where a kink curve is tangent to a
//    latitude line or two kink curves meet, with Gauss–Legendre nodes (default 2) on each piece:
//    the map is linear in latitude there, the rest smooth;
//  - along each such latitude line, the map is piecewise linear in longitude between column
//    centres (or constant per cell) and every crossing of a kink curve is known in closed form
//    (cos(λ − λa) = q), so ∫ B K dλ is a node sum with the 6th-order stencil of the node's hat
//    (or cell) function against a quintic K, except for the four nodes around each kink, whose
//    supports are integrated by Gauss pieces split at the kinks, or, at a crossing clear of the
//    other kinks on a bilinear map, whose stencil error is corrected from three values inside
//    of the kernel (at the horizon, where it vanishes linearly) or of its jump across the kink
//    (the sail plane, the terminator; gridded_cells_line.cpp).
// Cost: one kernel evaluation per map node in the cap per Gauss latitude, plus 3 per corrected
// crossing and ≈ 12 per other one; no algebraic tail from the map's kinks (gridded_accuracy
// prints the refinement study).
#include "gridded_cells.hpp"

#include "gridded_cells_line.hpp"
#include "gridded_fastmath.hpp"
#include "gridded_map_lookup.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace sailforce::earth::detail {
namespace {

CellCircle circle(const Eigen::Vector3d& axis, double c) {
  CellCircle k;
  k.ax = axis.x();
  k.ay = axis.y();
  k.az = axis.z();
  k.c = c;
  k.rho = std::hypot(k.ax, k.ay);
  k.lam = std::atan2(k.ay, k.ax);
  k.on = std::abs(c) < 1.0;
  return k;
}

// Latitudes where a line's kink structure changes inside the cap (P̂·r̂ ≥ H): each circle's
// extreme latitudes (tangent to a latitude line) and the points where two circles meet; a
// tangent or meeting point behind the horizon changes nothing on the cap. The tangents of the
// sail plane and the terminator and their meeting points inside the cap are strong: near them
// the along-line integral L(φ) has a (φ − φs)^(3/2) term of the kink's size (the sail plane or
// terminator nearly along the lines where the kernel is large), whose high derivatives reach
// several rows out. On the horizon (its extremes, and where another circle meets it) the kernel
// vanishes, and with it the kink: those only split the row band.
struct SpecialLatitudes {
  std::array<double, 16> lat{};
  std::array<bool, 16> strong{};
  std::array<bool, 16> albedo_only{};  // from the terminator: no kink for the OLR alone
  int n = 0;
  void add(double phi, bool is_strong, bool terminator) {
    lat[n] = phi;
    strong[n] = is_strong;
    albedo_only[n++] = terminator;
  }
};

SpecialLatitudes special_latitudes(const std::array<const CellCircle*, 3>& cs, const Eigen::Vector3d& rh, double H) {
  SpecialLatitudes out;
  const auto visible = [&](const Eigen::Vector3d& p) { return p.dot(rh) >= H - 1e-12; };
  const auto lat_of = [](const Eigen::Vector3d& p) { return std::asin(std::clamp(p.z(), -1.0, 1.0)); };
  for (int k = 0; k < 3; ++k) {  // cs[0] is the horizon: its extremes are the cap's own
    const CellCircle& c = *cs[k];
    if (!c.on) continue;
    const Eigen::Vector3d a(c.ax, c.ay, c.az);
    const Eigen::Vector3d north = Eigen::Vector3d::UnitZ() - c.az * a;
    const double nn = north.norm();
    if (!(nn > 1e-12)) {  // a latitude circle: every line lies on one side of it
      out.add(std::asin(std::clamp(c.c * c.az, -1.0, 1.0)), k > 0, k == 2);
      continue;
    }
    const double theta = std::acos(c.c);
    for (double sgn : {1.0, -1.0}) {
      const Eigen::Vector3d p = std::cos(theta) * a + sgn * (std::sin(theta) / nn) * north;
      if (k == 0 || visible(p)) out.add(lat_of(p), k > 0, k == 2);
    }
  }
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j) {
      const CellCircle &a = *cs[i], &b = *cs[j];
      if (!a.on || !b.on) continue;
      const Eigen::Vector3d va(a.ax, a.ay, a.az), vb(b.ax, b.ay, b.az);
      const double gab = va.dot(vb), den = 1.0 - gab * gab;
      if (!(den > 1e-12)) continue;
      const double al = (a.c - gab * b.c) / den, be = (b.c - gab * a.c) / den;
      const double g2 = (1.0 - (al * a.c + be * b.c)) / den;
      if (!(g2 >= 0.0)) continue;
      const Eigen::Vector3d w = va.cross(vb), p0 = al * va + be * vb;
      for (double sgn : {-1.0, 1.0}) {
        const Eigen::Vector3d p = p0 + sgn * std::sqrt(g2) * w;
        if (i == 0 || visible(p)) out.add(lat_of(p), i != 0, j == 2);  // on the horizon when i = 0
      }
    }
  return out;
}

// The month pair's longitude-filtered rows (the stencil's weights) of one map.
const float* filtered_rows(const PairedMonthMap& pm, const MapLookup& m) {
  return pm.lon_filtered_pair_data(0) + (m.d - pm.pair_data(0));
}

// Rows r0, r1 of one map for a line, with their node weights from the pass's cache.
LineSource line_source(const MapLookup& m, const RowCache& c, const std::vector<double>& values, int r0, int r1,
                       double s_row) {
  return {m.d + 2L * r0 * m.nlon,
          m.d + 2L * r1 * m.nlon,
          values.data() + c.offset[r0],
          values.data() + c.offset[r1],
          c.start[r0],
          c.start[r1],
          m.w1,
          s_row};
}

// Whether the circle c crosses the latitude line φ inside the cap (P̂·r̂ ≥ H) at an angle to the
// line whose cotangent exceeds s_max (arc along the line per arc across, |cos φ dλ/dφ|): there
// the crossing moves fast from line to line and L(φ) has large high derivatives. With cos d = q
// and sin d the crossings λa ± d need no trigonometry beyond φ's.
bool shallow_crossing(const CellCircle& c, double cphi, double sphi, const CellFrame& f, double s_max) {
  if (!c.on) return false;
  const double q = crossing_cos(c, cphi, sphi);
  if (!(std::abs(q) < 1.0)) return false;
  const double root = std::sqrt(1.0 - q * q);
  if (!(std::abs(q * sphi - c.az * cphi / c.rho) > s_max * root)) return false;
  const double ca = c.ax / c.rho, sa = c.ay / c.rho;
  for (double sgn : {1.0, -1.0}) {  // λa − d, λa + d
    const double cl = ca * q + sgn * sa * root, sl = sa * q - sgn * ca * root;
    if (cphi * (cl * f.rx + sl * f.ry) + sphi * f.rz >= f.R) return true;  // P̂·r ≥ R
  }
  return false;
}

// One pass over the rows of one grid, for the sources on it (null: not in this pass).
void cells_pass(const CellFrame& f, const CellCircle& horizon, const CellCircle& plane, const CellCircle& term,
                double lat_lo, double lat_hi, const SpecialLatitudes& special, const PairedMonthMap* olr_map,
                const MapLookup* olr, const PairedMonthMap* alb_map, const MapLookup* alb,
                const GriddedQuadrature& quad, CellSums& sums) {
  const MapLookup& m = olr ? *olr : *alb;
  const PairedMonthMap& pm = olr ? *olr_map : *alb_map;
  const GriddedCellRule& rule = quad.cell_rule();
  const GriddedQuadrature::Rule& lat_rule = quad.cell_lat_rule();
  const GriddedQuadrature::Rule& piece = quad.cell_piece_rule();
  CellGrid g{m.lon0 * kDegToRad,
             kDegToRad / m.inv_dlon,
             m.nlon,
             m.bilinear,
             rule.stencil,
             rule.horizon_ends && m.bilinear && rule.stencil,
             rule.kink_ends && m.bilinear && rule.stencil,
             std::cosh(kKinkEndMinRadius * kDegToRad / m.inv_dlon),
             pm.column_cos().data(),
             pm.column_sin().data(),
             piece.t.data(),
             piece.w.data(),
             static_cast<int>(piece.t.size())};
  const double lat0 = m.lat0 * kDegToRad, dlat = kDegToRad / m.inv_dlat;
  const int nlat = m.nlat;
  LineSource si, sa;
  // The pass's lines, gathered first (per thread, as sweeps evaluate side by side; kept between
  // evaluations, so that they allocate only while they grow).
  struct PassLine {
    double w_line, s_row;
    int r0, r1;
  };
  thread_local std::vector<PassLine> lines;
  thread_local std::vector<double> line_cphi, line_sphi;
  thread_local std::vector<double> cross_q, cross_d;  // [circle k][line i] at k·n + i
  thread_local std::vector<double> end_c;             // [weight m][line i] at m·n + i
  thread_local KinkPoints kinks;
  lines.clear();
  kinks.clear();
  line_cphi.clear();
  line_sphi.clear();
  // Row bands: bilinear, band k = [lat_k, lat_k+1] for k = −1 … nlat − 1 (the outer ones reach
  // the poles, where the map is the outer row's); cell means, band k = the row's cell; each split
  // at the special latitudes (a kink curve tangent to a latitude line makes the along-line
  // integral non-smooth in latitude there).
  const double off = g.tent ? 0.0 : -0.5;
  const int k_lo = std::max(g.tent ? -1 : 0, static_cast<int>(std::floor((lat_lo - lat0) / dlat - off)) - 1);
  const int k_hi = std::min(nlat - 1, static_cast<int>(std::floor((lat_hi - lat0) / dlat - off)) + 1);
  for (int k = k_lo; k <= k_hi; ++k) {
    double e0 = lat0 + (k + off) * dlat, e1 = e0 + dlat;
    if (k == (g.tent ? -1 : 0)) e0 = -kHalfPi;
    if (k == nlat - 1) e1 = kHalfPi;
    e0 = std::max(e0, lat_lo);
    e1 = std::min(e1, lat_hi);
    if (!(e1 > e0)) continue;
    const int r0 = std::clamp(k, 0, nlat - 1), r1 = g.tent ? std::clamp(k + 1, 0, nlat - 1) : r0;
    const double row_lat = lat0 + r0 * dlat;
    std::array<double, 18> cut{};
    int nc = 0;
    cut[nc++] = e0;
    bool near_strong = false;  // within special_rows rows of a strong special latitude
    const double reach = rule.special_rows * dlat;
    for (int i = 0; i < special.n; ++i) {
      if (special.lat[i] > e0 && special.lat[i] < e1) cut[nc++] = special.lat[i];
      near_strong = near_strong || (reach > 0.0 && special.strong[i] && (alb || !special.albedo_only[i]) &&
                                    special.lat[i] > e0 - reach && special.lat[i] < e1 + reach);
    }
    cut[nc++] = e1;
    sort_small(cut, 1, nc - 1);
    if (!near_strong && rule.shallow_slope > 0.0) {
      double sm, cm;
      fast_sincos(0.5 * (e0 + e1), sm, cm);
      near_strong = shallow_crossing(plane, cm, sm, f, rule.shallow_slope) ||
                    (alb && shallow_crossing(term, cm, sm, f, rule.shallow_slope));
    }
    const GriddedQuadrature::Rule& lr = near_strong ? quad.cell_special_rule() : lat_rule;
    for (int p = 0; p + 1 < nc; ++p)
      for (int sub = 0; sub < rule.lat_split; ++sub) {
        const double len = (cut[p + 1] - cut[p]) / rule.lat_split, a = cut[p] + sub * len;
        for (std::size_t t = 0; t < lr.t.size(); ++t) {
          const double phi = a + len * lr.t[t];
          // One sincos per line, for its weight and its points (fast_sincos: 1e-14, see its test).
          double sphi, cphi;
          fast_sincos(phi, sphi, cphi);
          cphi = std::max(0.0, cphi);
          lines.push_back({len * lr.w[t] * cphi, r1 == r0 ? 0.0 : (phi - row_lat) / dlat, r0, r1});
          line_cphi.push_back(cphi);
          line_sphi.push_back(sphi);
        }
      }
  }
  // Then the lines' crossings in one vector pass, and the lines in the order they were gathered.
  const int n_lines = static_cast<int>(lines.size());
  cross_q.resize(3 * lines.size());
  cross_d.resize(3 * lines.size());
  double* const q = cross_q.data();
  double* const d = cross_d.data();
  line_crossings({&horizon, &plane, &term}, n_lines, line_cphi.data(), line_sphi.data(),
                 {q, q + n_lines, q + 2 * n_lines}, {d, d + n_lines, d + 2 * n_lines});
  if (g.horizon_ends) {
    end_c.resize(2 * kHorizonEndWeights * lines.size());
    horizon_end_weights_lines(g, horizon.lam, n_lines, d, end_c.data());
  }
  // The rows' node weights blended in time once, over the columns their lines can see.
  thread_local RowCache rows;
  rows.reach.assign(static_cast<std::size_t>(nlat), -1.0);
  rows.full.assign(static_cast<std::size_t>(nlat), 0);
  for (int i = 0; i < n_lines; ++i) {
    if (!(q[i] < 1.0)) continue;  // behind the horizon
    const PassLine& l = lines[static_cast<std::size_t>(i)];
    for (const int r : {l.r0, l.r1}) {
      if (std::abs(q[i]) < 1.0) {
        rows.reach[r] = std::max(rows.reach[r], d[i]);
      } else {
        rows.full[r] = 1;
      }
    }
  }
  rows.layout(g, horizon.lam);
  if (olr) fill_row_values(rows, filtered_rows(*olr_map, *olr), m.nlon, olr->w1, rows.ir);
  if (alb) fill_row_values(rows, filtered_rows(*alb_map, *alb), m.nlon, alb->w1, rows.alb);
  for (int i = 0; i < n_lines; ++i) {
    const PassLine& l = lines[static_cast<std::size_t>(i)];
    if (olr) si = line_source(*olr, rows, rows.ir, l.r0, l.r1, l.s_row);
    if (alb) sa = line_source(*alb, rows, rows.alb, l.r0, l.r1, l.s_row);
    const LineCrossings cross{{q[i], q[n_lines + i], q[2 * n_lines + i]},
                              {d[i], d[n_lines + i], d[2 * n_lines + i]},
                              g.horizon_ends ? end_c.data() + i : nullptr,
                              n_lines};
    integrate_cell_line(f, g, horizon, plane, term, cross, line_cphi[static_cast<std::size_t>(i)],
                        line_sphi[static_cast<std::size_t>(i)], l.w_line, si, sa, kinks, sums);
  }
  kink_sum(f, g, kinks, sums);
}

}  // namespace

GriddedPrp gridded_prp_cells(const Eigen::Vector3d& r_gcrf_m, const Eigen::Vector3d& n_hat_gcrf,
                             const radiation::SailResponse& response, double a_c_mps2, const GriddedExitance& exitance,
                             const GriddedQuadrature& quadrature, double earth_radius_m) {
  const double R = earth_radius_m, r = r_gcrf_m.norm(), H = R / r;
  GriddedPrp out;
  out.h_ratio = H;
  const Eigen::Vector3d rhat = r_gcrf_m / r;
  const double n_dot_r = n_hat_gcrf.dot(rhat);
  out.front_in = n_dot_r >= 0.0;
  out.cos_pca = std::min(1.0, std::abs(n_dot_r));
  out.sin_pca = std::min(1.0, (n_hat_gcrf - n_dot_r * rhat).norm());

  const Eigen::Matrix3d& rot = exitance.rot_itrf_from_gcrf;
  const Eigen::Vector3d rv = rot * r_gcrf_m, nv = rot * n_hat_gcrf, sv = rot * exitance.sun_hat_gcrf;
  const Eigen::Vector3d rh = rv / r;
  const double gamma_m = std::acos(H);
  const bool ir_on = exitance.olr != nullptr;
  if ((ir_on && !exitance.olr->has_cell_weights()) || (exitance.albedo && !exitance.albedo->has_cell_weights()))
    throw std::invalid_argument("gridded PRP: the cell quadrature needs maps built with their cell weights");
  // The albedo part only when some of the cap is lit (Sun angle < π/2 + γm).
  const bool alb_on = exitance.albedo != nullptr && exitance.solar_flux_wpm2 > 0.0 && sv.dot(rh) > -std::sin(gamma_m);
  if (!ir_on && !alb_on) return out;

  CellFrame f{rv.x(),
              rv.y(),
              rv.z(),
              nv.x(),
              nv.y(),
              nv.z(),
              sv.x(),
              sv.y(),
              sv.z(),
              R,
              R * R,
              r * r + R * R,
              rv.dot(nv),
              r,
              std::hypot(rv.x(), rv.y()),
              exitance.solar_flux_wpm2,
              response.front,
              response.back};
  const CellCircle horizon = circle(rh, H);             // P̂·r̂ = H
  const CellCircle plane = circle(nv, rv.dot(nv) / R);  // l̂·n̂ = 0 ⇔ P̂·n̂ = (r·n̂)/R
  CellCircle term = circle(sv, 0.0);                    // cos ζ = 0
  term.on = term.on && alb_on;
  const SpecialLatitudes special = special_latitudes({&horizon, &plane, &term}, rh, H);
  const double lat_r = std::asin(std::clamp(rh.z(), -1.0, 1.0));
  const double lat_lo = std::max(-kHalfPi, lat_r - gamma_m), lat_hi = std::min(kHalfPi, lat_r + gamma_m);

  const MapLookup olr = ir_on ? MapLookup(*exitance.olr, exitance.olr_blend) : MapLookup();
  const MapLookup alb = alb_on ? MapLookup(*exitance.albedo, exitance.albedo_blend) : MapLookup();
  CellSums sums;
  const bool together = ir_on && alb_on && olr.same_grid(alb) && olr.bilinear == alb.bilinear;
  if (together) {
    cells_pass(f, horizon, plane, term, lat_lo, lat_hi, special, exitance.olr, &olr, exitance.albedo, &alb, quadrature,
               sums);
  } else {
    if (ir_on)
      cells_pass(f, horizon, plane, term, lat_lo, lat_hi, special, exitance.olr, &olr, nullptr, nullptr, quadrature,
                 sums);
    if (alb_on)
      cells_pass(f, horizon, plane, term, lat_lo, lat_hi, special, nullptr, nullptr, exitance.albedo, &alb, quadrature,
                 sums);
  }
  // Σ M F ΔΩ/(π c σ), 1/(cσ) = a_c/(2 S_sun); Σ f_l l̂ = r Σ f_l/l − R Σ f_l P/l.
  const double scale = a_c_mps2 / (2.0 * kSolarFlux1Au_wpm2 * kPi);
  const Eigen::Vector3d a_itrf =
      scale * (sums.normal * nv + sums.l_coef * rv - R * Eigen::Vector3d(sums.px, sums.py, sums.pz));
  out.acceleration_mps2 = rot.transpose() * a_itrf;
  out.irradiance_albedo_wpm2 = sums.irr_alb / kPi;
  out.irradiance_infrared_wpm2 = sums.irr_ir / kPi;
  out.elements = static_cast<int>(sums.points);
  return out;
}

}  // namespace sailforce::earth::detail
