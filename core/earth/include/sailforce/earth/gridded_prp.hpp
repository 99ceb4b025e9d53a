#pragma once
/// \file
/// Gridded-map planetary radiation pressure (model.md §7): the per-element integrand of §4.1
/// summed over the visible cap with an exitance that varies over the Earth (OLR map + albedo map ×
/// E_sun max(0, cos ζ)). This is the reference ("truth") model of the accuracy sweep.
///
/// Two discretisations (GriddedScheme). The cell scheme (model.md §7, option 3) integrates on the
/// map's own grid, cell by cell (gridded_cells.cpp has its comment). The ring scheme, below:
///
/// Discretisation (model.md §7, option 2 "Gauss grid"): frame ẑ = r̂, x̂ = in-plane part of n̂
/// (model.md takes n̂_out; the in-plane part of n̂ itself keeps the node layout continuous when the
/// faces swap at α⊕ = 90°, and only flips the ψ origin by π otherwise); element P = R(sin β cos ψ, sin β sin ψ, cos β)
/// with central angle β ∈ [0, γm], γm = acos(R/r), and azimuth ψ. The rings β_i are placed through the sail's nadir
/// angle η ∈ [0, φ] (sin β = l sin η/R, l = r(cos η − √(H² − sin²η))), so dΩ = sin η dη dψ exactly. Why not Gauss in β
/// directly: dΩ/dβ ∝ (r cos β − R) sin β/l³ has complex poles at cos β = (1/H + H)/2, i.e. β ≈ ±0.106i at 715 km, so
/// Gauss in β converges slowly (1e-2 with 8 nodes, 6e-6 with 16, against 2e-6 and 4e-16 in η for a uniform exitance at
/// α⊕ = 0). The integrand is only piecewise smooth, so the grid is cut at its kinks and each piece gets its own
/// Gauss–Legendre rule:
///  - in ψ, at ±ψ0 where the sail plane cuts the ring (cos θ = 0, the lit face changes),
///    cos ψ0 = ±(r − R cos β) cos α⊕/(R sin β sin α⊕) = ±cot η cot α⊕ (sign of n̂·r̂), and at the
///    albedo terminator
///    (cos ζ = 0);
///  - in η, at the rings where these cuts first appear: η_a = π/2 − α⊕ (sail plane, only when
///    α⊕ + φ > π/2) and the ring β_t = |π/2 − Ψ| (terminator; Ψ the Sun–Earth–sail angle). The
///    ring integral has an (η − η_cut)^{3/2} term there, and β(η) a √(φ − η) at the horizon, so
///    every η segment uses η = e0 + (e1 − e0)(3t² − 2t³), which makes such end-point terms smooth.
/// Rings with no cut use the periodic trapezoid rule in ψ (spectrally accurate for smooth
/// periodic integrands; its cos/sin table is precomputed). With a uniform exitance the sum
/// reproduces Eq. 18 to < 1e-6 at the default resolution (tests/prp_gridded); with the 1° CERES
/// maps the bilinear interpolant has a kink at every cell edge and the instantaneous error falls
/// only algebraically (bench/gridded_accuracy.cpp prints the table).
///
/// Maps: each month pair (m, m + 1 mod 12) is stored interleaved as float pairs, so one look-up
/// fetches both months (and, for the rings, OLR and albedo on one grid interleaved too:
/// InterleavedMonthMaps); the shipped maps are 16-bit quantised (steps 2^-7 W/m², 2^-15), which
/// float represents exactly. Spatial (bilinear/nearest) and time (linear/nearest) interpolation
/// follow EarthMap::value / month_blend exactly.

#include <sailforce/constants.hpp>
#include <sailforce/earth/maps.hpp>
#include <sailforce/radiation/flat_plate.hpp>

#include <Eigen/Core>

#include <vector>

namespace sailforce::earth {

/// One map prepared for the inner loop: month pairs interleaved as float, interpolation fixed.
/// Immutable after construction, thread-safe.
class PairedMonthMap {
 public:
  /// \param cell_weights also build the cell scheme's node weights (lon_filtered_pair_data(): as
  ///        much memory again; the ring scheme does not read them).
  PairedMonthMap(const EarthMap& map, SpatialInterpolation space, bool cell_weights = true);

  int nmonths() const { return nmonths_; }
  SpatialInterpolation spatial_interpolation() const { return space_; }
  /// Value at a point, months blended by `blend` (blend.month1 must be month0 + 1 mod 12, or
  /// weight1 = 0, as month_blend() returns). lat_deg ∈ [−90, 90], lon_deg any.
  double value(double lat_deg, double lon_deg, const MonthBlend& blend) const;

  // Grid for the inlined look-up of the quadrature loop.
  const float* pair_data(int month0) const { return data_.data() + 2 * cells_ * month0; }
  int nlat() const { return nlat_; }
  int nlon() const { return nlon_; }
  double lat0_deg() const { return lat0_deg_; }
  double lon0_deg() const { return lon0_deg_; }
  double inv_dlat_deg() const { return inv_dlat_; }
  double inv_dlon_deg() const { return inv_dlon_; }
  /// cos and sin of the column centres' longitudes (the cell quadrature's node table): nlon()
  /// + kColumnTail entries, the columns again from the first past the last, so that a run of up
  /// to kColumnTail nodes from any column reads on without wrapping.
  static constexpr int kColumnTail = 128;
  const std::vector<double>& column_cos() const { return col_cos_; }
  const std::vector<double>& column_sin() const { return col_sin_; }
  /// The cell scheme's node weights, as month pairs like pair_data(): each row filtered in
  /// longitude by the 6th-order stencil of the node's hat (bilinear) or cell (nearest). Only
  /// when built with cell_weights.
  bool has_cell_weights() const { return !lon_f_.empty(); }
  const float* lon_filtered_pair_data(int month0) const { return lon_f_.data() + 2 * cells_ * month0; }

 private:
  int nlat_, nlon_, nmonths_;
  long cells_;
  double lat0_deg_, lon0_deg_, inv_dlat_, inv_dlon_;
  SpatialInterpolation space_;
  std::vector<float> data_;  ///< [month0][row][column][2]: value of month0, of month0 + 1
  std::vector<double> col_cos_, col_sin_;
  std::vector<float> lon_f_;
};

/// OLR and albedo on one grid, interleaved for the ring quadrature's look-up: per month pair (m,
/// m + 1 mod 12) and cell the four floats [OLR m, OLR m + 1, albedo m, albedo m + 1], and column
/// 0 repeated after the last, so that a row's two bilinear corners are one contiguous 32-byte
/// read (no gathers, no seam test). Same values as the two PairedMonthMap's (float copies of
/// them). Immutable after construction, thread-safe.
class InterleavedMonthMaps {
 public:
  /// True when the two maps can be interleaved: the same grid and month count, both bilinear.
  static bool compatible(const PairedMonthMap& olr, const PairedMonthMap& albedo);
  /// True where the ring quadrature reads the store faster than the two maps apart: x86-64
  /// CPUs with AVX2 and FMA (elsewhere the quadrature ignores it; measured, docs/model.md §7).
  static bool faster_here();
  /// Throws std::invalid_argument when !compatible(olr, albedo).
  InterleavedMonthMaps(const PairedMonthMap& olr, const PairedMonthMap& albedo);

  /// Whether this store holds exactly these two maps (the quadrature uses it only then).
  bool holds(const PairedMonthMap* olr, const PairedMonthMap* albedo) const { return olr == olr_ && albedo == albedo_; }
  /// Start of month pair month0: [row][column 0 … nlon][4] floats.
  const float* quad_data(int month0) const { return data_.data() + 4 * cells_ * month0; }
  /// Cells per stored row (nlon + 1).
  int row_stride() const { return stride_; }

 private:
  const PairedMonthMap *olr_, *albedo_;
  int stride_;
  long cells_;  ///< nlat · (nlon + 1)
  std::vector<float> data_;
};

/// How the visible cap is summed.
enum class GriddedScheme {
  kRings,  ///< Gauss rings in the sail's nadir angle × azimuth, n_beta × n_psi (gridded_prp.cpp)
  /// On the map's own grid, cell by cell (gridded_cells.cpp): the interpolated map is smooth
  /// inside each cell, so the kinks at the cell edges cost nothing; independent of n_beta, n_psi.
  kCells,
};

/// Rule of the cell scheme. The defaults are the shipped scheme; the others exist for the
/// refinement study that shows it converged (gridded_accuracy, tests/prp_gridded).
struct GriddedCellRule {
  int lat_order = 2;    ///< Gauss nodes in latitude per row band (or piece of one), 1..8
  int lat_split = 1;    ///< equal sub-bands per row band, 1..16
  int piece_order = 2;  ///< Gauss nodes per longitude piece of a cut cell, 1..8
  /// true: uncut cells by the 6th-order node stencil; false: every cell by Gauss pieces.
  bool stencil = true;
  /// Row bands within special_rows rows of a latitude where the sail plane or the terminator is
  /// tangent to a latitude line or meets another kink curve inside the cap take
  /// max(special_order, lat_order) Gauss latitudes instead of lat_order (gridded_cells.cpp);
  /// 0 rows: none.
  int special_rows = 1;
  int special_order = 4;  ///< 1..8
  /// So do the row bands where the sail plane or the terminator crosses the band's middle
  /// latitude inside the cap at a shallow angle: arc along the line per arc across above this
  /// (finite, ≥ 0; 0: no such bands).
  double shallow_slope = 2.0;
  /// Bilinear maps with the stencil: where a latitude line crosses the horizon with no other
  /// kink within kHorizonEndClearance columns, the stencil's error over the four nodes around
  /// the crossing is corrected from three kernel values inside (the kernel vanishes linearly at
  /// the horizon) instead of integrating those nodes' cells by Gauss pieces.
  bool horizon_ends = true;
  /// Bilinear maps with the stencil: where a latitude line crosses the sail plane or the
  /// terminator with no other crossing within kHorizonEndClearance columns, the same correction
  /// from the kernel's jump across the kink (the difference of the smooth kernels of its two
  /// sides, which vanishes on the kink) at three points beside it, instead of Gauss pieces.
  bool kink_ends = true;
};
inline constexpr double kHorizonEndClearance = 5.0;
/// A kink takes the correction only where the kernel's nearest complex singularity (the sail,
/// l = 0) is at least this many columns away along its line: under the sail the kernel changes
/// on the scale of the altitude, 6.4 columns at 715 km, 2.9 at 318 km.
inline constexpr double kKinkEndMinRadius = 6.0;

/// Node counts of the quadrature. n_beta Gauss nodes across the cap (in η) and n_psi
/// azimuth nodes per full ring; when the cap or a ring is cut (file comment) the nodes are shared
/// out in proportion to the piece lengths (rounded to the nearest integer, at least
/// kMinNodesPerPiece), then raised to the next order of a fixed ladder (precomputed rules).
struct GriddedResolution {
  int n_beta = 16;
  int n_psi = 32;
};
inline constexpr int kMinNodesPerPiece = 6;
inline constexpr int kMaxBetaNodes = 2000;
inline constexpr int kMaxPsiNodes = 8000;

/// Everything state-independent: Gauss rules for every order the resolution can use and the
/// trapezoid cos/sin table. Construct once per model.
class GriddedQuadrature {
 public:
  explicit GriddedQuadrature(GriddedResolution resolution, GriddedScheme scheme = GriddedScheme::kRings,
                             GriddedCellRule cells = {});
  const GriddedResolution& resolution() const { return res_; }
  GriddedScheme scheme() const { return scheme_; }
  const GriddedCellRule& cell_rule() const { return cells_; }

  struct Rule {
    std::vector<double> t;  ///< nodes on [0, 1]
    std::vector<double> w;  ///< weights, sum 1
  };
  /// The smallest precomputed order ≥ n (n above the resolution's maximum order gets that order).
  const Rule& rule_at_least(int n) const {
    const int last = static_cast<int>(ladder_index_.size()) - 1;
    return rules_[ladder_index_[n < last ? n : last]];
  }
  const std::vector<double>& ring_cos() const { return ring_cos_; }
  const std::vector<double>& ring_sin() const { return ring_sin_; }
  /// Gauss rules of the cell scheme on [0, 1]: latitude, and longitude pieces.
  const Rule& cell_lat_rule() const { return cell_lat_; }
  const Rule& cell_piece_rule() const { return cell_piece_; }
  const Rule& cell_special_rule() const { return cell_special_; }

 private:
  GriddedResolution res_;
  GriddedScheme scheme_;
  GriddedCellRule cells_;
  Rule cell_lat_, cell_piece_, cell_special_;
  std::vector<Rule> rules_;
  std::vector<int> ladder_index_;  ///< n → index into rules_
  std::vector<double> ring_cos_, ring_sin_;
};

/// The radiating Earth at one epoch.
struct GriddedExitance {
  const PairedMonthMap* olr = nullptr;  ///< OLR [W/m²], used directly as exitance; null: no IR
  MonthBlend olr_blend;
  const PairedMonthMap* albedo = nullptr;  ///< albedo coefficient [1]; null: no albedo part
  MonthBlend albedo_blend;
  /// Optional: olr and albedo interleaved (built from these two), the ring quadrature's faster
  /// look-up where InterleavedMonthMaps::faster_here(); the same values either way. Null, another
  /// pair, or another CPU: the two maps are read apart.
  const InterleavedMonthMaps* interleaved = nullptr;
  double solar_flux_wpm2 = kSolarFlux1Au_wpm2;                       ///< E_sun multiplying the albedo
  Eigen::Vector3d sun_hat_gcrf = Eigen::Vector3d::UnitX();           ///< unit Earth → Sun direction
  Eigen::Matrix3d rot_itrf_from_gcrf = Eigen::Matrix3d::Identity();  ///< map frame
};

/// Result of one evaluation; vectors in GCRF.
struct GriddedPrp {
  Eigen::Vector3d acceleration_mps2 = Eigen::Vector3d::Zero();
  /// Irradiance on a plate facing the Earth (normal −r̂), Σ (M/π) (l̂·r̂) ΔΩ [W/m²]; for a uniform
  /// exitance M it equals M·H², so irradiance/H² is an equivalent uniform exitance comparable to
  /// the spherical models' S.
  double irradiance_albedo_wpm2 = 0.0;
  double irradiance_infrared_wpm2 = 0.0;
  double h_ratio = 0.0;   ///< H = R/r
  double cos_pca = 1.0;   ///< cos α⊕ = |n̂·r̂|
  double sin_pca = 0.0;   ///< sin α⊕
  bool front_in = true;   ///< n̂·r̂ ≥ 0
  int elements = 0;       ///< grid nodes summed
  int beta_segments = 0;  ///< pieces of the cap's radial range (1 … 3)
};

/// Gridded PRP acceleration, model.md §7:
///   a = Σ_k M_k/(π c σ) ΔΩ_k F(l̂_k),  1/(cσ) = a_c/(2 S_sun) (model.md §1),
///   M_k = OLR(P_k) + a(P_k) E_sun max(0, P̂_k·û_sun),
/// F the two-sided flat-plate response (flat_plate.hpp: lit face from sign(l̂·n̂), emission along n̂).
/// - r_gcrf_m: sail position [m], |r| > earth_radius_m (else std::domain_error).
/// - n_hat_gcrf: unit sail normal.
/// Not multiplied by the shadow factor. Thread-safe, no allocation.
GriddedPrp gridded_prp(const Eigen::Vector3d& r_gcrf_m, const Eigen::Vector3d& n_hat_gcrf,
                       const radiation::SailResponse& response, double a_c_mps2, const GriddedExitance& exitance,
                       const GriddedQuadrature& quadrature, double earth_radius_m = kEarthRadius_m);

}  // namespace sailforce::earth
