#pragma once
// Internal: one latitude line of the cell scheme (gridded_cells.cpp has the scheme's comment).

#include <sailforce/radiation/flat_plate.hpp>

#include <array>
#include <vector>

namespace sailforce::earth::detail {

// 6th-order node stencils along a line (centre, ±1, ±2): h Σ s_o K_{j+o} integrates the node's
// hat (bilinear) or cell (cell means) against K exactly for K a quintic; from
// K + h²K″/12 + h⁴K⁗/360 (hat) and K + h²K″/24 + h⁴K⁗/1920 (cell), K″ and K⁗ by central
// differences. The (1, 10, 1)/12 stencil's h⁴ term is 1e-4 of a node under a 715 km sail.
inline constexpr std::array<double, 3> kTentStencil6{4656.0 / 5760, 576.0 / 5760, -24.0 / 5760};
inline constexpr std::array<double, 3> kBoxStencil6{5178.0 / 5760, 308.0 / 5760, -17.0 / 5760};

// Per-evaluation constants, in the map frame (ITRF), lengths in metres.
struct CellFrame {
  double rx, ry, rz;         // sail position r
  double nx, ny, nz;         // n̂
  double sx, sy, sz;         // û_sun
  double R, R2, rr2, rn, r;  // R, R², r² + R², r·n̂, |r|
  double rxy;                // √(rx² + ry²)
  double e_sun;              // E_sun [W/m²]
  radiation::FaceResponse front, back;
};

// Sums over the cap: Σ W f_n, Σ W f_l/l (the coefficient of r), Σ W f_l P/l, and the two
// irradiances Σ M dΩ (l̂·r̂); W = M dΩ.
struct CellSums {
  double normal = 0, l_coef = 0, px = 0, py = 0, pz = 0, irr_ir = 0, irr_alb = 0;
  long points = 0;
};

// A circle P̂·a = c on the unit sphere (the horizon, the sail plane's trace, the terminator), with
// the polar form of a for the crossings of a latitude line.
struct CellCircle {
  double ax = 0, ay = 0, az = 0, c = 0, rho = 0, lam = 0;
  bool on = false;
};

// Where the latitude line (cos φ, sin φ) meets the circle c: cos(λ − λa) = q; |q| ≥ 1, no
// crossing (±2 for a line on the circle's axis: 2 when the whole line is on the side P̂·a < c).
inline double crossing_cos(const CellCircle& c, double cphi, double sphi) {
  // Without branches (a division under a condition keeps line_crossings' vector loop scalar).
  const double den = cphi * c.rho, num = c.c - sphi * c.az;
  const bool on_axis = !(den > 1e-15);
  const double ratio = num / (on_axis ? 1.0 : den);
  return on_axis ? (num > 0.0 ? 2.0 : -2.0) : ratio;
}

// Where latitude lines meet the horizon, the sail plane's trace and the terminator (in that
// order): q = crossing_cos() and d = acos q, the crossings at λa ± d when |q| < 1 (d unread
// otherwise). line_crossings() fills them for a whole pass's lines in one vector loop.
// The horizon end correction's weights per crossing: 4 nodes × 3 kernel points.
inline constexpr int kHorizonEndWeights = 12;

struct LineCrossings {
  std::array<double, 3> q, d;
  // The horizon end correction's weights c[d][i] of the line's west (h = 0) and east (h = 1)
  // crossing at end_c[(kHorizonEndWeights h + 3 d + i)·end_stride] (horizon_end_weights_lines),
  // or null.
  const double* end_c = nullptr;
  long end_stride = 0;
};
// For n lines: q[k][i], d[k][i] of circle k and line i (arrays of n each).
void line_crossings(const std::array<const CellCircle*, 3>& circles, int n, const double* cphi, const double* sphi,
                    const std::array<double*, 3>& q, const std::array<double*, 3>& d);

// One map on one latitude line: rows row0, row1 (float month pairs), blended by w_month in
// time and s_row in latitude; both null: the source is off. node0/1 are the same rows filtered
// in longitude (PairedMonthMap::lon_filtered_pair_data, the node weights), already blended in
// time for the pass's columns (RowCache): node0[j − start0] is column j, unwrapped.
struct LineSource {
  const float* row0 = nullptr;
  const float* row1 = nullptr;
  const double* node0 = nullptr;
  const double* node1 = nullptr;
  long start0 = 0, start1 = 0;
  double w_month = 0, s_row = 0;
  double at(long j) const {
    const float* a = row0 + 2 * j;
    const float* b = row1 + 2 * j;
    const double va = a[0] + w_month * (a[1] - a[0]), vb = b[0] + w_month * (b[1] - b[0]);
    return va + s_row * (vb - va);
  }
};

// The grid of one pass and the rule.
struct CellGrid {
  double lon0_rad, dlon_rad;
  int nlon;
  bool tent;  // bilinear (the node's hat function) or cell mean (the cell's box)
  bool stencil;
  bool horizon_ends;                // GriddedCellRule::horizon_ends (bilinear maps only)
  bool kink_ends;                   // GriddedCellRule::kink_ends (bilinear maps only)
  double kink_cosh;                 // cosh(kKinkEndMinRadius Δλ)
  const double *col_cos, *col_sin;  // nlon + PairedMonthMap::kColumnTail entries
  const double *piece_t, *piece_w;
  int piece_n;
};

// Longitude [rad] as a column coordinate (column centres at integers).
inline double column_x(const CellGrid& g, double lam_rad) { return (lam_rad - g.lon0_rad) * (1.0 / g.dlon_rad); }

// A column index within a turn or two of [0, nlon), wrapped into it by subtractions.
inline long wrap_column(long j, long nlon) {
  while (j < 0) j += nlon;
  while (j >= nlon) j -= nlon;
  return j;
}

// The node weights of a pass's rows, blended in time once per evaluation (a row serves the
// Gauss lines of the two row bands beside it): the columns row r's lines can see, start[r] …
// start[r] + count[r] − 1 (unwrapped, as partial lines number their nodes; 0 … nlon − 1 for
// full circles), at offset[r] in each source's values. One layout for the pass's sources.
struct RowCache {
  // Set before layout(): per row, the largest half-width d [rad] of its partial lines' visible
  // parts λ = lam ± d (−1: none), and whether a line of it sees the whole circle.
  std::vector<double> reach;
  std::vector<char> full;
  std::vector<long> start, count, offset;
  long total = 0;
  std::vector<double> ir, alb;  // the values of each source (as the pass has them)
  void layout(const CellGrid& g, double lam_rad);
};
// c's values of one map (`values`: c.ir or c.alb) from its month-paired filtered rows `filtered`
// (nlon columns per row) blended by w_month.
void fill_row_values(const RowCache& c, const float* filtered, long nlon, double w_month, std::vector<double>& values);

// The end correction's 2 × kHorizonEndWeights weights of n lines whose horizon crossings are at
// λh ∓ d_h[i], into out[m·n + i], m = kHorizonEndWeights h + 3 d + i.
void horizon_end_weights_lines(const CellGrid& g, double lam_h, int n, const double* d_h, double* out);

// The kink corrections' points of a pass's lines, summed after the lines in one vector pass
// (kink_sum): at each point the jump D = K_right − K_left of the kernel across its kink, the
// smooth kernels of the kink's two sides both continued to the point. plane: 1 for the sail
// plane (D from the two faces' coefficients), 0 for the terminator (D = ±(the albedo kernel
// with cos ζ unclamped)); sign: the side right of the kink (increasing λ), +1 for the front face
// or the lit side, −1 for the back face or the dark side.
struct KinkPoints {
  std::vector<double> x, cphi, sphi, wir, walb, plane, sign;
  void clear() {
    for (std::vector<double>* v : {&x, &cphi, &sphi, &wir, &walb, &plane, &sign}) v->clear();
  }
  void push(double x_col, double cp, double sp, double w_ir, double w_alb, bool is_plane, double side) {
    x.push_back(x_col);
    cphi.push_back(cp);
    sphi.push_back(sp);
    wir.push_back(w_ir);
    walb.push_back(w_alb);
    plane.push_back(is_plane ? 1.0 : 0.0);
    sign.push_back(side);
  }
};
void kink_sum(const CellFrame& f, const CellGrid& g, const KinkPoints& p, CellSums& s);

// Adds ∫ M F dΩ along the latitude φ given by cphi = cos φ ≥ 0 and sphi = sin φ (line weight
// w_line: Gauss weight × dφ × cos φ), whose crossings with the three circles are `cross`.
void integrate_cell_line(const CellFrame& f, const CellGrid& g, const CellCircle& horizon, const CellCircle& plane,
                         const CellCircle& terminator, const LineCrossings& cross, double cphi, double sphi,
                         double w_line, const LineSource& ir, const LineSource& alb, KinkPoints& kinks, CellSums& out);

}  // namespace sailforce::earth::detail
