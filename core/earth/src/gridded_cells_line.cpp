// One latitude line of the cell scheme: ∫ B(λ) K(λ) dλ with B the map interpolant along the line
// (piecewise linear between column centres, or constant per cell) and K the smooth kernel
// M-weight × dΩ/dA × F(l̂), kinked only where the line crosses the horizon, the sail plane or the
// terminator. Uncut nodes take a 6th-order node stencil (exact for B against a quintic K); the
// nodes whose stencil a kink reaches are replaced by Gauss pieces split at the kinks, except at a
// kink clear of the others, where the stencil's error is corrected instead (from the kernel at a
// horizon crossing, from the kernel's jump at a sail-plane or terminator crossing).
#include "gridded_cells_line.hpp"

#include "gauss.hpp"
#include "gridded_fastmath.hpp"

#include <sailforce/earth/gridded_prp.hpp>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>

namespace sailforce::earth::detail {
namespace {

// 128: most lines' stencil nodes (≈ 80 along an orbit at 715 km) and their Gauss pieces fit one
// batch each; every kernel_sum call ends in a reduction of seven sums (64 took 4–7 % longer).
constexpr int kBatch = 128;
static_assert(kBatch <= PairedMonthMap::kColumnTail, "a batch reads on into the column tables' tail");
constexpr int kMaxBreaks = 6;             // 2 horizon, 2 sail plane, 2 terminator
constexpr int kMaxBand = 4 * kMaxBreaks;  // the nodes whose 5-node stencil a kink crosses

struct PointBatch {
  alignas(64) double cl[kBatch];    // cos λ
  alignas(64) double sl[kBatch];    // sin λ
  alignas(64) double wir[kBatch];   // OLR × weight [W/m² rad²]
  alignas(64) double walb[kBatch];  // albedo × weight [rad²]
  alignas(64) double x[kBatch];     // column coordinate of a Gauss point (cl, sl still to fill)
  int n = 0;
};

// cos λ, sin λ of Gauss points at column coordinates x (λ = λ0 + x Δλ).
SAILFORCE_SIMD_CLONES void lon_sincos(int n, double lon0, double dlon, const double* __restrict x,
                                      double* __restrict cl, double* __restrict sl) {
#pragma omp simd
  for (int i = 0; i < n; ++i) fast_sincos(wrap_pi(lon0 + x[i] * dlon), sl[i], cl[i]);
}

// Node weights of the nodes j0 … j0 + count − 1 (unwrapped, inside the rows' cached columns)
// along a line times scale.
SAILFORCE_SIMD_CLONES void node_values(const LineSource& src, long j0, int count, double scale,
                                       double* __restrict out) {
  const double* __restrict a = src.node0 + (j0 - src.start0);
  const double* __restrict b = src.node1 + (j0 - src.start1);
  const double s = src.s_row;
#pragma omp simd
  for (int i = 0; i < count; ++i) out[i] = scale * (a[i] + s * (b[i] - a[i]));
}

// The sail-frame constants of the per-point kernel, copied out of CellFrame so that they stay
// loop invariants in the vector loops.
struct KernelConstants {
  // The Sun direction comes scaled by E_sun (cos ζ·E_sun is all the kernels read of it), and the
  // factor R² of dΩ/dA is applied to the sums, not to each point (every sum is linear in it).
  double rx, ry, rz, nx, ny, nz, esx, esy, esz, R, R2, rr2, rn, r, R_over_r;
  // The faces' coefficients: q = specular normal − transversal, d diffuse, e emission, t transversal.
  double qa, qb, da, db, ea, eb, ta, tb;
  explicit KernelConstants(const CellFrame& f)
      : rx(f.rx),
        ry(f.ry),
        rz(f.rz),
        nx(f.nx),
        ny(f.ny),
        nz(f.nz),
        esx(f.e_sun * f.sx),
        esy(f.e_sun * f.sy),
        esz(f.e_sun * f.sz),
        R(f.R),
        R2(f.R2),
        rr2(f.rr2),
        rn(f.rn),
        r(f.r),
        R_over_r(f.R / f.r),
        qa(f.front.specular_normal - f.front.transversal),
        qb(f.back.specular_normal - f.back.transversal),
        da(f.front.diffuse_normal),
        db(f.back.diffuse_normal),
        ea(f.front.emission),
        eb(f.back.emission),
        ta(f.front.transversal),
        tb(f.back.transversal) {}
};

// The kernel's geometry at P = (px, py, pz): P·r, 1/l, dΩ/dA / R² = cos ϑ/(l² R²) with cos ϑ =
// (P·r − R)/l (not clamped at the horizon), u = l̂·n̂, E_sun cos ζ (not clamped at the
// terminator) and l̂·r̂.
struct PointGeometry {
  double d, il, dom, u, cze, lr;
};
inline PointGeometry point_geometry(const KernelConstants& k, double px, double py, double pz) {
  PointGeometry p;
  p.d = px * k.rx + py * k.ry + pz * k.rz;
  p.il = 1.0 / std::sqrt(k.rr2 - 2.0 * k.R * p.d);
  p.dom = (p.d - k.R) * (p.il * p.il * p.il);
  p.u = (k.rn - k.R * (px * k.nx + py * k.ny + pz * k.nz)) * p.il;
  p.cze = px * k.esx + py * k.esy + pz * k.esz;
  p.lr = (k.r - k.R_over_r * p.d) * p.il;
  return p;
}

// The face lit from l̂·n̂ = u (front for u > 0), as signed coefficients: with them the normal
// term q|u|u + d u + e|u| is u (q' u + d') and the transversal t|u| is t' u (q' = q, d' = d + e,
// t' = t for the front; −q, d − e, −t for the back), chosen branch-free (one vector body).
struct LitFace {
  double quad, lin, trans;
};
inline LitFace lit_face(const KernelConstants& k, double u) {
  const bool front = u > 0.0;
  return {front ? k.qa : -k.qb, front ? k.da + k.ea : k.db - k.eb, front ? k.ta : -k.tb};
}

// The kernel summed over a batch of points on one line (P = (cφ cλ, cφ sλ, sφ)).
SAILFORCE_SIMD_CLONES void kernel_sum(const CellFrame& f, double cphi, double sphi, int n, const double* __restrict cl,
                                      const double* __restrict sl, const double* __restrict wir,
                                      const double* __restrict walb, CellSums& s) {
  const KernelConstants k(f);
  double s_n = 0, s_l = 0, s_x = 0, s_y = 0, s_ir = 0, s_alb = 0;
#pragma omp simd reduction(+ : s_n, s_l, s_x, s_y, s_ir, s_alb)
  for (int i = 0; i < n; ++i) {
    const double px = cphi * cl[i], py = cphi * sl[i];
    const PointGeometry p = point_geometry(k, px, py, sphi);
    const double dom = std::max(p.dom, 0.0);  // zero behind the horizon
    const double m_ir = wir[i] * dom, m_alb = std::max(p.cze, 0.0) * walb[i] * dom;
    const double wmu = (m_ir + m_alb) * p.u;
    const LitFace face = lit_face(k, p.u);
    const double fl = face.trans * wmu * p.il;
    s_n += wmu * (face.quad * p.u + face.lin);
    s_l += fl;
    s_x += fl * px;
    s_y += fl * py;
    s_ir += m_ir * p.lr;
    s_alb += m_alb * p.lr;
  }
  const double R2 = k.R2;  // dΩ/dA's factor, applied once
  s.normal += R2 * s_n;
  s.l_coef += R2 * s_l;
  s.px += R2 * s_x;
  s.py += R2 * s_y;
  s.pz += R2 * (sphi * s_l);
  s.irr_ir += R2 * s_ir;
  s.irr_alb += R2 * s_alb;
  s.points += n;
}

inline long floor_l(double x) { return static_cast<long>(std::floor(x)); }

// The horizon end correction. Along a line, with x in columns and the visible side x > xh (the
// other end mirrored), the kernel is K(x) = Kₑ(x)·[x > xh] with Kₑ smooth and Kₑ(xh) = 0 (dΩ/dA
// carries the factor P·r − R). The stencil sum Σ_m W_m K_m = Σ_j B_j Σ_o s_o K_{j+o} errs
// against Σ_j B_j ∫ hat_j K only at the nodes j whose stencil or hat reaches xh, the four
// j = c − 1 … c + 2 (c = ⌊xh⌋), by e_j = ∫ hat_j K − Σ_o s_o K_{j+o} (per column). With
// Kₑ = a₁t + a₂t² + a₃t³ (t = x − xh) and the a_k from K at t = τ_i, the correction
// Σ_j B_j e_j = Σ_i K(xh + τ_i) Σ_j B_j c_ji, where c_ji = Σ_k e_j(t^k) V⁻¹_ki, V_ik = τ_i^k.
constexpr int kEndTerms = 3;
constexpr std::array<double, kEndTerms> kEndTau{0.5, 1.0, 1.5};

// c[d][i] for the node c − 1 + d, d = 0 … 3, at θ = xh − c ∈ [0, 1), straight from the integrals,
// for Kₑ = a₁t + … + a_Terms t^Terms fitted at t = tau.
template <int Terms>
void end_weights_direct(const std::array<double, Terms>& tau, double theta, double c[4][Terms]) {
  static_assert(Terms <= 5);
  const std::array<double, 3>& s6 = kTentStencil6;
  Eigen::Matrix<double, Terms, Terms> v;
  for (int i = 0; i < Terms; ++i)
    for (int k = 0; k < Terms; ++k) v(i, k) = std::pow(tau[i], k + 1);
  const Eigen::Matrix<double, Terms, Terms> v_inv = v.inverse();
  const GaussRule<4> gauss;  // on [−1, 1]; exact for the hat times t^k up to k = 6
  for (int d = 0; d < 4; ++d) {
    const double p = d - 1.0;  // the node, relative to c
    std::array<double, Terms> e{};
    // ∫ hat(x − p) t^k over x > θ: the hat's two linear pieces, each clipped at θ.
    for (const double side : {-1.0, 1.0}) {
      double lo = side < 0 ? p - 1.0 : p, hi = side < 0 ? p : p + 1.0;
      lo = std::max(lo, theta);
      if (!(hi > lo)) continue;
      for (int q = 0; q < 4; ++q) {
        const double x = lo + 0.5 * (hi - lo) * (1.0 + gauss.x[q]), t = x - theta;
        const double w = 0.5 * (hi - lo) * gauss.w[q] * (1.0 - std::abs(x - p));
        double tk = t;
        for (int k = 0; k < Terms; ++k, tk *= t) e[k] += w * tk;
      }
    }
    for (int o = -2; o <= 2; ++o) {  // − Σ_o s_o t^k over the stencil's nodes inside
      const double t = p + o - theta;
      if (!(t > 0.0)) continue;
      const double s = s6[o < 0 ? -o : o];
      double tk = t;
      for (int k = 0; k < Terms; ++k, tk *= t) e[k] -= s * tk;
    }
    for (int i = 0; i < Terms; ++i) {
      c[d][i] = 0.0;
      for (int k = 0; k < Terms; ++k) c[d][i] += e[k] * v_inv(k, i);
    }
  }
}

// On [0, 1) each c[d][i](θ) is a polynomial of degree ≤ Terms + 2 (the clipped hat integrals;
// the stencil's nodes inside do not change): its coefficients, interpolated once.
template <int Terms>
struct EndTable {
  static constexpr int kCoef = Terms + 3;
  std::array<double, Terms> tau;
  std::array<std::array<std::array<double, kCoef>, Terms>, 4> poly{};  // [d][i][power]
  explicit EndTable(const std::array<double, Terms>& t) : tau(t) {
    Eigen::Matrix<double, kCoef, kCoef> v;
    Eigen::Matrix<double, kCoef, 4 * Terms> rhs;
    for (int q = 0; q < kCoef; ++q) {
      const double th = (q + 0.5) / kCoef;
      for (int k = 0; k < kCoef; ++k) v(q, k) = std::pow(th, k);
      double c[4][Terms];
      end_weights_direct<Terms>(tau, th, c);
      for (int d = 0; d < 4; ++d)
        for (int i = 0; i < Terms; ++i) rhs(q, Terms * d + i) = c[d][i];
    }
    const Eigen::Matrix<double, kCoef, 4 * Terms> coef = v.fullPivLu().solve(rhs);
    for (int d = 0; d < 4; ++d)
      for (int i = 0; i < Terms; ++i)
        for (int k = 0; k < kCoef; ++k) poly[d][i][k] = coef(k, Terms * d + i);
  }
  void weights(double theta, double c[4][Terms]) const {
    for (int d = 0; d < 4; ++d)
      for (int i = 0; i < Terms; ++i) {
        const std::array<double, kCoef>& a = poly[d][i];
        double y = a[kCoef - 1];
        for (int k = kCoef - 2; k >= 0; --k) y = a[k] + theta * y;
        c[d][i] = y;
      }
  }
};

// The corrections are for bilinear maps (hats, kTentStencil6).
const EndTable<kEndTerms>& horizon_end_table() {
  static const EndTable<kEndTerms> table(kEndTau);
  return table;
}

// At a kink (the sail plane, the terminator) the same correction, for the jump D = K_right −
// K_left, which vanishes on the kink. It is exact for a cubic D; what it leaves is the stencil's
// error on [x > xk]·(D − that cubic), a function smooth to its third derivative only, so the
// cubic must be close to D's Taylor polynomial at the kink, not a fit over the stencil's reach:
// where the sail plane passes under the sail D changes on the scale of the altitude (6.4
// columns at 715 km), and the points 0.5, 1, 1.5 of the horizon left 1.7e-5 of |a| on a uniform
// Earth there, 0.25, 0.5, 0.75 4.6e-6 (closer points give the same; spread to 4 columns, worse).
constexpr int kKinkTerms = 3;
const EndTable<kKinkTerms>& kink_table() {
  static const EndTable<kKinkTerms> table({0.25, 0.5, 0.75});
  return table;
}

}  // namespace

// The weights of every line's two ends in one vector pass (≈ 300 ends per evaluation, twelve
// degree-5 polynomials each), from the crossings' column coordinates as the line computes them.
SAILFORCE_SIMD_CLONES void horizon_end_weights_lines(const CellGrid& g, double lam_h, int n,
                                                     const double* __restrict d_h, double* __restrict out) {
  static_assert(4 * kEndTerms == kHorizonEndWeights);
  const EndTable<kEndTerms>& table = horizon_end_table();
  constexpr int kCoef = EndTable<kEndTerms>::kCoef;
  for (int h = 0; h < 2; ++h)
    for (int d = 0; d < 4; ++d)
      for (int k = 0; k < kEndTerms; ++k) {
        const std::array<double, kCoef>& a = table.poly[d][k];
        double* __restrict o = out + static_cast<long>(kHorizonEndWeights * h + kEndTerms * d + k) * n;
#pragma omp simd
        for (int i = 0; i < n; ++i) {
          // θ = uh − ⌊uh⌋, uh = ±xh (the east end mirrored), xh at λh ∓ d as in the line.
          const double xh = column_x(g, h == 0 ? lam_h - d_h[i] : lam_h + d_h[i]);
          const double uh = h == 0 ? xh : -xh, theta = uh - std::floor(uh);
          double y = a[kCoef - 1];
          for (int m = kCoef - 2; m >= 0; --m) y = a[m] + theta * y;
          o[i] = y;
        }
      }
}

// The kink corrections' jumps (KinkPoints), all lines of a pass in one vector loop. Across the
// sail plane the lit face changes: with |u| = s u on the face of sign s (front +1), the two
// faces' smooth kernels differ by s_R wm u [(q_f + q_b) u + (d_f − d_b) + (e_f + e_b)] in the
// normal sum and s_R wm u (t_f + t_b)/l in the transversal ones (s_R: the face right of the
// kink); the irradiances do not change. Across the terminator the albedo kernel with cos ζ
// unclamped on the lit side, zero on the dark one.
SAILFORCE_SIMD_CLONES void kink_sum(const CellFrame& f, const CellGrid& g, const KinkPoints& p, CellSums& s) {
  const int n = static_cast<int>(p.x.size());
  if (n == 0) return;
  const KernelConstants k(f);
  const double q_sum = k.qa + k.qb, d_diff = k.da - k.db, e_sum = k.ea + k.eb, t_sum = k.ta + k.tb;
  const double lon0 = g.lon0_rad, dlon = g.dlon_rad;
  const double* __restrict x = p.x.data(), * __restrict cphi = p.cphi.data(), * __restrict sphi = p.sphi.data();
  const double* __restrict wir = p.wir.data(), * __restrict walb = p.walb.data();
  const double* __restrict plane = p.plane.data(), * __restrict side = p.sign.data();
  double s_n = 0, s_l = 0, s_x = 0, s_y = 0, s_z = 0, s_alb = 0;
#pragma omp simd reduction(+ : s_n, s_l, s_x, s_y, s_z, s_alb)
  for (int i = 0; i < n; ++i) {
    double sl, cl;
    fast_sincos(wrap_pi(lon0 + x[i] * dlon), sl, cl);
    const double px = cphi[i] * cl, py = cphi[i] * sl, pz = sphi[i];
    const PointGeometry pg = point_geometry(k, px, py, pz);  // dΩ/dA unclamped: the smooth kernel
    const double u = pg.u, pl = plane[i], sg = side[i];
    // Sail plane: both faces' kernels at the lit fraction max(cos ζ, 0).
    const double wm = (wir[i] + std::max(pg.cze, 0.0) * walb[i]) * pg.dom;
    const double n_plane = sg * wm * u * (q_sum * u + d_diff + e_sum), l_plane = sg * wm * u * t_sum * pg.il;
    // Terminator: the face that is lit there, the albedo weight at cos ζ itself.
    const LitFace face = lit_face(k, u);
    const double m_t = sg * pg.cze * walb[i] * pg.dom;
    const double n_term = m_t * u * (face.quad * u + face.lin);
    const double l_term = face.trans * u * m_t * pg.il;
    const double fl = pl * l_plane + (1.0 - pl) * l_term;
    s_n += pl * n_plane + (1.0 - pl) * n_term;
    s_l += fl;
    s_x += fl * px;
    s_y += fl * py;
    s_z += fl * pz;
    s_alb += (1.0 - pl) * m_t * pg.lr;
  }
  const double R2 = k.R2;  // dΩ/dA's factor, applied once
  s.normal += R2 * s_n;
  s.l_coef += R2 * s_l;
  s.px += R2 * s_x;
  s.py += R2 * s_y;
  s.pz += R2 * s_z;
  s.irr_alb += R2 * s_alb;
  s.points += n;
}

void RowCache::layout(const CellGrid& g, double lam_rad) {
  const std::size_t nrows = reach.size();
  start.assign(nrows, 0);
  count.assign(nrows, 0);
  offset.assign(nrows, 0);
  total = 0;
  for (std::size_t r = 0; r < nrows; ++r) {
    const double d = reach[r];
    if (!(d >= 0.0) && !full[r]) continue;
    long lo = g.nlon, hi = 0;  // [lo, hi)
    if (full[r]) lo = 0, hi = g.nlon;
    if (d >= 0.0) {  // a column each side beyond the lines' own ceil / floor of their crossings
      lo = std::min(lo, static_cast<long>(std::floor(column_x(g, lam_rad - d))));
      hi = std::max(hi, static_cast<long>(std::floor(column_x(g, lam_rad + d))) + 2);
    }
    start[r] = lo;
    count[r] = hi - lo;
    offset[r] = total;
    total += count[r];
  }
}

SAILFORCE_SIMD_CLONES void fill_row_values(const RowCache& c, const float* filtered, long nlon, double w_month,
                                           std::vector<double>& values) {
  values.resize(static_cast<std::size_t>(c.total));
  for (std::size_t r = 0; r < c.count.size(); ++r) {
    if (c.count[r] == 0) continue;
    const float* __restrict row = filtered + 2L * static_cast<long>(r) * nlon;
    double* __restrict out = values.data() + c.offset[r];
    long j = wrap_column(c.start[r], nlon);
    for (long done = 0; done < c.count[r];) {  // contiguous runs up to the seam
      const long run = std::min<long>(c.count[r] - done, nlon - j);
      const float* __restrict a = row + 2 * j;
#pragma omp simd
      for (long i = 0; i < run; ++i) out[done + i] = a[2 * i] + w_month * (a[2 * i + 1] - a[2 * i]);
      done += run;
      j = 0;
    }
  }
}

// crossing_cos() and fast_acos() for every line of a pass at once: ≈ 150 lines × 3 circles per
// evaluation, each a division, a square root and an arctangent polynomial, which one line at a
// time ran as scalar code.
SAILFORCE_SIMD_CLONES void line_crossings(const std::array<const CellCircle*, 3>& circles, int n,
                                          const double* __restrict cphi, const double* __restrict sphi,
                                          const std::array<double*, 3>& q_out, const std::array<double*, 3>& d_out) {
  for (int k = 0; k < 3; ++k) {
    const CellCircle c = *circles[k];  // a local copy: its members stay loop invariants
    double* __restrict q_k = q_out[k];
    double* __restrict d_k = d_out[k];
#pragma omp simd
    for (int i = 0; i < n; ++i) {
      const double q = crossing_cos(c, cphi[i], sphi[i]);
      q_k[i] = q;
      d_k[i] = fast_acos(q);
    }
  }
}

// Cloned like the vector passes: the line's own bookkeeping (crossings, band, edits, pieces) is
// scalar, but with AVX's three-operand forms and FMA it costs ≈ 8 % less of an evaluation.
SAILFORCE_SIMD_CLONES void integrate_cell_line(const CellFrame& f, const CellGrid& g, const CellCircle& horizon,
                                               const CellCircle& plane, const CellCircle& terminator,
                                               const LineCrossings& cross, double cphi, double sphi, double w_line,
                                               const LineSource& ir, const LineSource& alb, KinkPoints& kinks,
                                               CellSums& out) {
  const auto x_of = [&](double lam) { return column_x(g, lam); };
  const long nlon = g.nlon;
  const auto wrap = [nlon](long j) { return wrap_column(j, nlon); };

  // Visible part of the line: P̂·r̂ > H, i.e. cos(λ − λr) > q.
  const double q = cross.q[0];
  const bool partial = std::abs(q) < 1.0;
  if (!partial && q >= 1.0) return;  // the whole line is behind the horizon
  const double xa = partial ? x_of(horizon.lam - cross.d[0]) : 0.0,
               xb = partial ? x_of(horizon.lam + cross.d[0]) : static_cast<double>(nlon);
  // The kinks along the line: x, which circle (0 horizon, 1 sail plane, 2 terminator), and
  // whether the side right of it (increasing λ) is inside the circle's arc around λa
  // (P̂·a > c: the visible side of the horizon, the side of the sail plane from which P sees the
  // sail's back face, l̂·n̂ < 0, the lit side of the terminator).
  std::array<double, kMaxBreaks> brk{};
  std::array<int, kMaxBreaks> kind{};
  std::array<bool, kMaxBreaks> right_in{};
  int nb = 0;
  if (partial) {
    brk[nb] = xa, kind[nb] = 0, right_in[nb++] = true;
    brk[nb] = xb, kind[nb] = 0, right_in[nb++] = false;
  }
  // (A loop, not a lambda called twice: GCC kept such a lambda out of line and out of the clones.)
  for (int k = 1; k <= (alb.row0 ? 2 : 1); ++k) {
    const CellCircle& c = k == 1 ? plane : terminator;
    if (!c.on || !(std::abs(cross.q[k]) < 1.0)) continue;
    for (const double sgn : {-1.0, 1.0}) {  // λa − d (the arc on its right), λa + d
      double x = x_of(c.lam + sgn * cross.d[k]);
      if (partial) {
        x -= nlon * std::floor((x - xa) / nlon);  // into [xa, xa + nlon)
        if (!(x > xa && x < xb)) continue;
      }
      brk[nb] = x, kind[nb] = k, right_in[nb++] = sgn < 0.0;
    }
  }
  // Kinks clear of every other one (the horizon's two ends of each other by twice that) take a
  // correction (horizon_end_weights, kink_sum) instead of band nodes; distances on a full
  // circle go round it.
  const auto gap = [&](double a, double b) {
    double d = std::abs(a - b);
    if (!partial) {
      d = std::fmod(d, static_cast<double>(nlon));
      d = std::min(d, nlon - d);
    }
    return d;
  };
  // A kink's correction needs the jump's Taylor series to converge well over the stencil's
  // reach: its radius is the distance to the kernel's nearest complex singularity, l = 0, where
  // l² = A − B cos(λ − λr) vanishes, at λr ± i acosh(A/B) (λr the sub-sail longitude).
  const double bxy = 2.0 * f.R * f.rxy * cphi, axy = f.rr2 - 2.0 * f.R * f.rz * sphi;
  const auto smooth_enough = [&](double x) {
    if (!(axy < bxy * g.kink_cosh)) return true;  // acosh(A/B) ≥ the radius: the whole line
    const double im = std::acosh(std::max(1.0, axy / bxy)) / g.dlon_rad, x_sub = x_of(horizon.lam);
    const double dx = x - x_sub - nlon * std::nearbyint((x - x_sub) / nlon);
    return im * im + dx * dx >= kKinkEndMinRadius * kKinkEndMinRadius;
  };
  std::array<bool, kMaxBreaks> fixed{};
  for (int k = 0; k < nb; ++k) {
    fixed[k] = kind[k] == 0
                   ? partial && g.horizon_ends && cross.end_c != nullptr && xb - xa > 2.0 * kHorizonEndClearance
                   : g.kink_ends && smooth_enough(brk[k]);
    for (int m = 0; m < nb && fixed[k]; ++m)
      if (m != k && !(kind[k] == 0 && kind[m] == 0)) fixed[k] = gap(brk[k], brk[m]) > kHorizonEndClearance;
  }
  const bool end_fix[2] = {partial && fixed[0], partial && fixed[1]};

  // The band: the nodes whose stencil a kink without a correction reaches (the four around it),
  // sorted and unique (a full circle's indices wrapped into [0, nlon)), so that the cells two
  // band nodes share are neighbours in the task list below. The all-Gauss mode (no stencil)
  // needs no band.
  std::array<long, kMaxBand> band{};
  int n_band = 0;
  const auto same = [&](long a, long b) { return partial ? a == b : wrap(a) == wrap(b); };
  if (g.stencil) {
    for (int k = 0; k < nb; ++k) {
      if (fixed[k]) continue;
      for (long o = -1; o <= 2; ++o) {
        // Insertion keeps the band sorted whatever order the kinks come in.
        const long j = partial ? floor_l(brk[k]) + o : wrap(floor_l(brk[k]) + o);
        int m = n_band;
        while (m > 0 && band[m - 1] > j) --m;
        if (m > 0 && band[m - 1] == j) continue;
        for (int t = n_band; t > m; --t) band[t] = band[t - 1];
        band[m] = j;
        ++n_band;
      }
    }
  }
  const bool ir_on = ir.row0 != nullptr, alb_on = alb.row0 != nullptr;
  const auto value = [&](long j, double& vi, double& va) SAILFORCE_INLINE_LAMBDA {
    const long jm = wrap(j);
    vi = ir_on ? ir.at(jm) : 0.0;
    va = alb_on ? alb.at(jm) : 0.0;
  };

  // Node weights: the 6th-order stencils (kTentStencil6, kBoxStencil6). A band node's stencil
  // share comes off the weights and its support is integrated by Gauss pieces instead (tasks).
  const std::array<double, 3>& s6 = g.tent ? kTentStencil6 : kBoxStencil6;
  const double w_node = w_line * g.dlon_rad;
  const long j_lo = partial ? static_cast<long>(std::ceil(xa)) : 0;
  const long n_nodes = partial ? floor_l(xb) - j_lo + 1 : nlon;
  // A band node's stencil share, w_node × its values, comes off the nodes k − 2 … k + 2 (k: the
  // node's index in the batches' numbering). On a full circle a band node within two of the seam
  // reaches across it too: its edit is repeated a turn away (below), so that no edit wraps.
  struct Edit {
    long k;
    double wi, wa;
  };
  std::array<Edit, kMaxBand + 8> edits;  // + the copies: ≤ 8 (≤ 4 seam nodes, or ≤ 4 columns)
  int n_edits = 0;
  struct Task {
    long c;
    double v0i, v0a, v1i, v1a;  // shares of the cell's left and right corner
  };
  std::array<Task, 2 * kMaxBand> tasks;
  int n_tasks = 0;
  const auto task = [&](long c, bool right, double vi, double va) SAILFORCE_INLINE_LAMBDA {
    // Nodes in ascending order ask for cells j − 1 and j: a cell asked for again is the last
    // task, or on a full circle the first (cell −1 ≡ nlon − 1).
    int m = -1;
    if (n_tasks > 0 && same(tasks[n_tasks - 1].c, c)) {
      m = n_tasks - 1;
    } else if (n_tasks > 1 && !partial && same(tasks[0].c, c)) {
      m = 0;
    } else {
      m = n_tasks;
      tasks[n_tasks++] = {c, 0.0, 0.0, 0.0, 0.0};
    }
    (right ? tasks[m].v1i : tasks[m].v0i) = vi;
    (right ? tasks[m].v1a : tasks[m].v0a) = va;
  };
  for (int e = 0; e < n_band && g.stencil; ++e) {
    const long j = band[e];
    double vi, va;
    value(j, vi, va);
    edits[n_edits++] = {partial ? j - j_lo : j, w_node * vi, w_node * va};
    if (g.tent) {
      task(j - 1, true, vi, va);
      task(j, false, vi, va);
    }
  }

  PointBatch pb;
  const auto flush = [&]() SAILFORCE_INLINE_LAMBDA {
    if (pb.n > 0) lon_sincos(pb.n, g.lon0_rad, g.dlon_rad, pb.x, pb.cl, pb.sl);
    if (pb.n > 0) kernel_sum(f, cphi, sphi, pb.n, pb.cl, pb.sl, pb.wir, pb.walb, out);
    pb.n = 0;
  };

  // A correction's point weights Σ_d B(node_d) c(d, i) over the four nodes node_d = first +
  // step·d around its kink (horizon ends and kinks alike).
  const auto correction_weights = [&](long first, long step, auto&& c, auto& wi, auto& wa) SAILFORCE_INLINE_LAMBDA {
    for (int d = 0; d < 4; ++d) {
      double vi, va;
      value(first + step * d, vi, va);
      for (std::size_t i = 0; i < wi.size(); ++i) {
        const double w = c(d, static_cast<int>(i));
        wi[i] += vi * w;
        wa[i] += va * w;
      }
    }
  };

  // The end corrections: three points inside each corrected horizon crossing, weighted by the
  // four nodes' map values (the other end mirrored: x → −x keeps the hats and the stencil).
  for (int h = 0; h < 2; ++h) {
    if (!end_fix[h]) continue;
    const double sgn = h == 0 ? 1.0 : -1.0, xh = h == 0 ? xa : xb, uh = sgn * xh, cu = std::floor(uh);
    const double* const c = cross.end_c + kHorizonEndWeights * h * cross.end_stride;  // c[d][i]: (3 d + i)·stride
    std::array<double, kEndTerms> wi{}, wa{};
    const long step = h == 0 ? 1 : -1;
    correction_weights(
        step * (static_cast<long>(cu) - 1), step,
        [&](int d, int i) { return c[(kEndTerms * d + i) * cross.end_stride]; }, wi, wa);
    for (int i = 0; i < kEndTerms; ++i) {
      pb.x[pb.n] = xh + sgn * kEndTau[i];
      pb.wir[pb.n] = w_node * wi[i];
      pb.walb[pb.n] = w_node * wa[i];
      if (++pb.n == kBatch) flush();
    }
  }

  // The kink corrections: the four nodes' map values against the weights at the kink's column
  // position, for the jump at three points right of it (kink_sum evaluates it there).
  for (int k = 0; k < nb && g.kink_ends; ++k) {
    if (!fixed[k] || kind[k] == 0) continue;
    const double cu = std::floor(brk[k]);
    const EndTable<kKinkTerms>& table = kink_table();
    double c[4][kKinkTerms];
    table.weights(brk[k] - cu, c);
    std::array<double, kKinkTerms> wi{}, wa{};
    correction_weights(
        static_cast<long>(cu) - 1, 1, [&](int d, int i) { return c[d][i]; }, wi, wa);
    const bool is_plane = kind[k] == 1;
    const double side = right_in[k] == is_plane ? -1.0 : 1.0;  // back face / dark side: −1
    for (int i = 0; i < kKinkTerms; ++i)
      kinks.push(brk[k] + table.tau[i], cphi, sphi, w_node * wi[i], w_node * wa[i], is_plane, side);
  }

  // Gauss pieces, split at the kinks and at the visible ends.
  std::array<double, kMaxBreaks> inside{};
  const auto pieces = [&](double x0, double x1, auto&& weight) {
    if (partial) {
      x0 = std::max(x0, xa);
      x1 = std::min(x1, xb);
    }
    if (!(x1 > x0)) return;
    int ni = 0;
    for (int k = 0; k < nb; ++k) {
      const double x = partial ? brk[k] : brk[k] - nlon * std::floor((brk[k] - x0) / nlon);
      if (x > x0 && x < x1) inside[ni++] = x;
    }
    sort_small(inside, 0, ni);
    double e0 = x0;
    for (int p = 0; p <= ni; ++p) {
      const double e1 = p < ni ? inside[p] : x1, len = e1 - e0;
      for (int t = 0; t < g.piece_n; ++t) {
        const double x = e0 + len * g.piece_t[t];
        double wi, wa;
        weight(x, wi, wa);
        const double w = w_node * len * g.piece_w[t];
        pb.x[pb.n] = x;
        pb.wir[pb.n] = w * wi;
        pb.walb[pb.n] = w * wa;
        if (++pb.n == kBatch) flush();
      }
      e0 = e1;
    }
  };
  const auto cell_piece = [&](long c, double v0i, double v0a, double v1i, double v1a) {
    pieces(static_cast<double>(c), static_cast<double>(c + 1), [&](double x, double& wi, double& wa) {
      const double t = x - c;
      wi = (1.0 - t) * v0i + t * v1i;
      wa = (1.0 - t) * v0a + t * v1a;
    });
  };
  if (g.tent && g.stencil) {
    for (int m = 0; m < n_tasks; ++m) cell_piece(tasks[m].c, tasks[m].v0i, tasks[m].v0a, tasks[m].v1i, tasks[m].v1a);
  } else if (g.tent) {  // all Gauss: every cell of the visible part, both corners
    const long c_first = partial ? floor_l(xa) : 0, c_last = partial ? floor_l(xb) : nlon - 1;
    for (long c = c_first; c <= c_last; ++c) {
      double v0i, v0a, v1i, v1a;
      value(c, v0i, v0a);
      value(c + 1, v1i, v1a);
      cell_piece(c, v0i, v0a, v1i, v1a);
    }
  } else {
    const auto do_box = [&](long j) {
      double vi, va;
      value(j, vi, va);
      pieces(j - 0.5, j + 0.5, [&](double, double& wi, double& wa) {
        wi = vi;
        wa = va;
      });
    };
    if (!g.stencil) {
      const long j0 = partial ? floor_l(xa + 0.5) : 0, j1 = partial ? floor_l(xb + 0.5) : nlon - 1;
      for (long j = j0; j <= j1; ++j) do_box(j);
    } else {
      for (int k = 0; k < n_band; ++k) do_box(band[k]);
    }
  }

  // The stencil nodes, in batches; the last one with the Gauss points gathered above.
  if (g.stencil) {
    if (!partial) {  // copies a turn or two away (two only on maps of one or two columns)
      for (int e = 0, n0 = n_edits; e < n0; ++e)
        for (const long turn : {-2, -1, 1, 2}) {
          const Edit d = edits[e];
          const long k = d.k + turn * nlon;
          if (k + 2 >= 0 && k - 2 < nlon) edits[n_edits++] = {k, d.wi, d.wa};
        }
    }
    // The batch's weights with kPad slots each side: an edit whose node lies within two of the
    // batch writes its five neighbours unchecked, the slots outside the batch taking the excess.
    constexpr int kPad = 8;  // ≥ 4, and a multiple of 8 keeps wi, wa 64-byte aligned
    alignas(64) double wi_pad[kBatch + 2 * kPad], wa_pad[kBatch + 2 * kPad];
    double* const wi = wi_pad + kPad;
    double* const wa = wa_pad + kPad;
    if (!ir_on) std::fill_n(wi, kBatch, 0.0);
    if (!alb_on) std::fill_n(wa, kBatch, 0.0);
    for (long k0 = 0; k0 < n_nodes; k0 += kBatch) {
      const int n = static_cast<int>(std::min<long>(kBatch, n_nodes - k0));
      // The weights: the filtered rows' values × w_node (a source that is off keeps its zeros; an
      // edit's excess past the batch lands in the pads).
      if (ir_on) node_values(ir, j_lo + k0, n, w_node, wi);
      if (alb_on) node_values(alb, j_lo + k0, n, w_node, wa);
      for (int e = 0; e < n_edits; ++e) {
        const Edit& d = edits[e];
        const long p = d.k - k0;
        if (p < -2 || p > n + 1) continue;
        double* const a = wi + p;
        double* const b = wa + p;
        a[-2] -= s6[2] * d.wi, a[-1] -= s6[1] * d.wi, a[0] -= s6[0] * d.wi, a[1] -= s6[1] * d.wi, a[2] -= s6[2] * d.wi;
        b[-2] -= s6[2] * d.wa, b[-1] -= s6[1] * d.wa, b[0] -= s6[0] * d.wa, b[1] -= s6[1] * d.wa, b[2] -= s6[2] * d.wa;
      }
      // cos λ, sin λ straight from the column table (its tail repeats the first columns).
      const long jm0 = wrap(j_lo + k0);
      if (k0 + n == n_nodes && pb.n > 0 && n + pb.n <= kBatch) {
        // The last batch takes the line's Gauss points too: one kernel call (and one reduction
        // of its seven sums) fewer per line. The points overwrite the pads' excess, unused here.
        lon_sincos(pb.n, g.lon0_rad, g.dlon_rad, pb.x, pb.cl, pb.sl);
        alignas(64) double cl[kBatch], sl[kBatch];
        std::copy_n(g.col_cos + jm0, n, cl);
        std::copy_n(g.col_sin + jm0, n, sl);
        std::copy_n(pb.cl, pb.n, cl + n);
        std::copy_n(pb.sl, pb.n, sl + n);
        std::copy_n(pb.wir, pb.n, wi + n);
        std::copy_n(pb.walb, pb.n, wa + n);
        kernel_sum(f, cphi, sphi, n + pb.n, cl, sl, wi, wa, out);
        pb.n = 0;
      } else {
        kernel_sum(f, cphi, sphi, n, g.col_cos + jm0, g.col_sin + jm0, wi, wa, out);
      }
    }
  }
  flush();
}
}  // namespace sailforce::earth::detail
