#include <sailforce/earth/gridded_prp.hpp>

#include "gridded_cells.hpp"
#include "gridded_fastmath.hpp"
#include "gridded_map_lookup.hpp"
#include "gridded_ring_values.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

namespace sailforce::earth {
namespace {

using detail::bilinear_values_interleaved;
using detail::CellBatch;
using detail::fast_acos;
using detail::fast_atan2;
using detail::fast_sincos;
using detail::kBatch;
using detail::kHalfPi;
using detail::MapLookup;
using detail::sort_small;

// Sums of the integrand over the nodes, each node's weight w = ψ weight × its ring's dΩ/dψ.
struct NodeSums {
  double normal = 0.0;    // Σ w M f_n          (along n̂)
  double photon_x = 0.0;  // Σ w M f_l l̂·x̂    (cap frame)
  double photon_y = 0.0;  // Σ w M f_l l̂·ŷ
  double photon_z = 0.0;  // Σ w M f_l l̂·ẑ
  double albedo = 0.0;    // Σ w M_alb l̂·ẑ
  double infrared = 0.0;  // Σ w M_IR l̂·ẑ
};

// The nodes of all rings are gathered in batches of kBatch (a ring's nodes may span two), each
// node carrying its position and line of sight, so a batch mixes rings and every pass runs over
// full batches: element position → latitude and longitude; bilinear cells (indices, weights) of
// each map; the month-blended map values (scalar loads, or both maps at once from the
// interleaved store with AVX2: gridded_ring_values.hpp); w·M with the lit albedo factor; the
// two-sided face response summed with the weights. Nearest-cell maps take a scalar look-up
// instead of the middle two. On x86-64 GCC builds the vector passes are also compiled for
// x86-64-v3 (AVX2 + FMA) and the loader picks that clone on CPUs that have it (ifunc); other
// builds use the baseline ISA.
struct NodeBatch {
  alignas(64) double px[kBatch];  // element P̂ (ITRF)
  alignas(64) double py[kBatch];
  alignas(64) double pz[kBatch];
  alignas(64) double lx[kBatch];  // line of sight l̂ (cap frame: x̂ along n̂'s in-plane part, ẑ = r̂)
  alignas(64) double ly[kBatch];
  alignas(64) double lz[kBatch];
  alignas(64) double w[kBatch];      // ψ weight × dΩ/dψ of the node's ring
  alignas(64) double lat[kBatch];    // [deg]
  alignas(64) double lon[kBatch];    // [deg]
  alignas(64) double wm[kBatch];     // w·M [W/m²]
  alignas(64) double m_ir[kBatch];   // OLR [W/m²]
  alignas(64) double m_alb[kBatch];  // albedo coefficient, then E_sun max(0, cos ζ) a [W/m²]
  int n = 0;
};

// One ring's element P̂ = cos ψ xs + sin ψ ys + zc (ITRF: xs, ys the cap axes × sin β, zc the
// axis × cos β) and line of sight l̂ = (−ρ cos ψ, −ρ sin ψ, lz); d_omega its dΩ/dψ factor.
struct RingGeometry {
  double xs[3], ys[3], zc[3];
  double rho, lz, d_omega;
};

// The element and line of sight of a ring's node at (cos ψ, sin ψ).
struct NodeAt {
  double px, py, pz, lx, ly;
};
inline NodeAt node_at(const RingGeometry& g, double cp, double sp) {
  return {cp * g.xs[0] + sp * g.ys[0] + g.zc[0], cp * g.xs[1] + sp * g.ys[1] + g.zc[1],
          cp * g.xs[2] + sp * g.ys[2] + g.zc[2], -g.rho * cp, -g.rho * sp};
}

// A cut of a ring in ψ with its cos and sin.
struct PsiCut {
  double psi, c, s;
};

// Both faces' coefficients, picked per node by the sign of l̂·n̂.
struct FacePair {
  radiation::FaceResponse front, back;
};

// Nodes at (cos ψ, sin ψ) with ψ weights wt into the batch at b.n (n ≤ kBatch − b.n).
SAILFORCE_SIMD_CLONES void ring_nodes(const RingGeometry& g, int n, const double* __restrict cp,
                                      const double* __restrict sp, const double* __restrict wt, NodeBatch& b) {
  const int at = b.n;
  double* __restrict px = b.px + at;
  double* __restrict py = b.py + at;
  double* __restrict pz = b.pz + at;
  double* __restrict lx = b.lx + at;
  double* __restrict ly = b.ly + at;
  double* __restrict lz = b.lz + at;
  double* __restrict w = b.w + at;
  const double lz0 = g.lz, dw = g.d_omega;
#pragma omp simd
  for (int i = 0; i < n; ++i) {
    const NodeAt e = node_at(g, cp[i], sp[i]);
    px[i] = e.px;
    py[i] = e.py;
    pz[i] = e.pz;
    lx[i] = e.lx;
    ly[i] = e.ly;
    lz[i] = lz0;
    w[i] = dw * wt[i];
  }
  b.n = at + n;
}

// Node pairs of a ring's cut arcs waiting for their cos and sin: ψ = ψ_mid ± δ of their arc,
// weight w (with dΩ/dψ) each. The Gauss rules are symmetric about t = 1/2 (gauss.hpp mirrors
// nodes and weights), so a node and its mirror share one sincos; all the pairs of a ring go
// through one loop (an arc alone has 3–16 pairs, too few for 4-wide vectors).
struct ArcPairs {
  alignas(64) double delta[kBatch / 2], cm[kBatch / 2], sm[kBatch / 2], w[kBatch / 2];
  int n = 0;
};

// The elements of the pending pairs into the batch at b.n (2 a.n ≤ kBatch − b.n): the nodes
// ψ_mid + δ first, then their mirrors.
SAILFORCE_SIMD_CLONES void arc_node_pairs(const RingGeometry& g, const ArcPairs& a, NodeBatch& b) {
  const int at = b.n, n = a.n;
  double* __restrict px = b.px + at, * __restrict qx = b.px + at + n;
  double* __restrict py = b.py + at, * __restrict qy = b.py + at + n;
  double* __restrict pz = b.pz + at, * __restrict qz = b.pz + at + n;
  double* __restrict lx = b.lx + at, * __restrict mx = b.lx + at + n;
  double* __restrict ly = b.ly + at, * __restrict my = b.ly + at + n;
  double* __restrict lz = b.lz + at, * __restrict mz = b.lz + at + n;
  double* __restrict w = b.w + at, * __restrict v = b.w + at + n;
  const RingGeometry gl = g;  // a local copy: the batch's stores cannot alias it
  const double lz0 = g.lz;
#pragma omp simd
  for (int j = 0; j < n; ++j) {
    double sd, cd;
    fast_sincos(a.delta[j], sd, cd);
    const double cc = a.cm[j] * cd, ss = a.sm[j] * sd, sc = a.sm[j] * cd, cs = a.cm[j] * sd;
    const NodeAt e = node_at(gl, cc - ss, sc + cs);  // ψ_mid + δ
    const NodeAt f = node_at(gl, cc + ss, sc - cs);  // ψ_mid − δ
    px[j] = e.px;
    py[j] = e.py;
    pz[j] = e.pz;
    qx[j] = f.px;
    qy[j] = f.py;
    qz[j] = f.pz;
    lx[j] = e.lx;
    ly[j] = e.ly;
    mx[j] = f.lx;
    my[j] = f.ly;
    lz[j] = lz0;
    mz[j] = lz0;
    w[j] = a.w[j];
    v[j] = a.w[j];
  }
  b.n = at + 2 * n;
}

// Pairs for the nodes t[0 … n) of one arc (the lower half) into p (n ≤ kBatch / 2 − p.n).
void add_pairs(double arc, double cm, double sm, double dw, const double* __restrict t, const double* __restrict wt,
               int n, ArcPairs& p) {
  double* __restrict delta = p.delta + p.n, * __restrict c = p.cm + p.n, * __restrict s = p.sm + p.n, * __restrict w = p.w + p.n;
#pragma omp simd
  for (int i = 0; i < n; ++i) {
    delta[i] = arc * (t[i] - 0.5);
    c[i] = cm;
    s[i] = sm;
    w[i] = dw * wt[i];
  }
  p.n += n;
}

// Pass A.
SAILFORCE_SIMD_CLONES void element_lat_lon_deg(int n, const double* __restrict px, const double* __restrict py,
                                               const double* __restrict pz, double* __restrict lat_deg,
                                               double* __restrict lon_deg) {
#pragma omp simd
  for (int i = 0; i < n; ++i) {
    lat_deg[i] = kRadToDeg * fast_atan2(pz[i], std::sqrt(px[i] * px[i] + py[i] * py[i]));
    lon_deg[i] = kRadToDeg * fast_atan2(py[i], px[i]);
  }
}

// Bilinear cells of a batch for one map (CellBatch, gridded_ring_values.hpp).
SAILFORCE_SIMD_CLONES void bilinear_cells(const MapLookup& m, int row_stride, int n, const double* __restrict lat_deg,
                                          const double* __restrict lon_deg, CellBatch& out) {
  const double last_row = m.nlat - 1;
  const int max_r0 = m.nlat > 1 ? m.nlat - 2 : 0;
  const double has_rows = m.nlat > 1 ? 1.0 : 0.0;
  const double nlon = m.nlon;
#pragma omp simd
  for (int i = 0; i < n; ++i) {
    const double fr = std::clamp((lat_deg[i] - m.lat0) * m.inv_dlat, 0.0, last_row);
    double fc = (lon_deg[i] - m.lon0) * m.inv_dlon;
    fc -= nlon * std::floor(fc * m.inv_nlon);  // [0, nlon]
    const int r0 = std::clamp(static_cast<int>(fr), 0, max_r0);
    const int c0 = std::clamp(static_cast<int>(fc), 0, m.nlon - 1);
    out.k[i] = r0 * row_stride + c0;
    out.dc[i] = c0 + 1 == m.nlon ? 1 - m.nlon : 1;
    out.wr[i] = has_rows * (fr - r0);
    out.wc[i] = fc - c0;
  }
}

// The month-blended bilinear value of one map at a node: corners a, a + dc (row r0) and b, b + dc
// (row r0 + 1), weights p = (1 − wr, wr) ⊗ (1 − wc, wc), each corner a float month pair.
struct BilinearCorners {
  long a, b, dc;
  double p00, p01, p10, p11;
};
inline BilinearCorners bilinear_corners(const CellBatch& c, int i, long drow) {
  const double wr = c.wr[i], wc = c.wc[i];
  return {c.k[i], c.k[i] + drow, c.dc[i], (1.0 - wr) * (1.0 - wc), (1.0 - wr) * wc, wr * (1.0 - wc), wr * wc};
}
inline double bilinear_at(const float* __restrict d, double w_month, const BilinearCorners& q) {
  const double v0 = q.p00 * d[2 * q.a] + q.p01 * d[2 * (q.a + q.dc)] + q.p10 * d[2 * q.b] + q.p11 * d[2 * (q.b + q.dc)];
  const double v1 = q.p00 * d[2 * q.a + 1] + q.p01 * d[2 * (q.a + q.dc) + 1] + q.p10 * d[2 * q.b + 1] +
                    q.p11 * d[2 * (q.b + q.dc) + 1];
  return v0 + w_month * (v1 - v0);
}

// Pass B on the vector path: the values of one map at a batch.
SAILFORCE_SIMD_CLONES void bilinear_values(const MapLookup& m, const CellBatch& c, int n, double* __restrict v) {
  const long drow = m.nlat > 1 ? m.nlon : 0;
#pragma omp simd
  for (int i = 0; i < n; ++i) v[i] = bilinear_at(m.d, m.w1, bilinear_corners(c, i, drow));
}

// Pass B for two maps on one grid (OLR and albedo): one walk over the shared cells.
SAILFORCE_SIMD_CLONES void bilinear_values2(const MapLookup& m1, const MapLookup& m2, const CellBatch& c, int n,
                                            double* __restrict v1, double* __restrict v2) {
  const long drow = m1.nlat > 1 ? m1.nlon : 0;
#pragma omp simd
  for (int i = 0; i < n; ++i) {
    const BilinearCorners q = bilinear_corners(c, i, drow);
    v1[i] = bilinear_at(m1.d, m1.w1, q);
    v2[i] = bilinear_at(m2.d, m2.w1, q);
  }
}

// w·M per node, and the irradiance sums; the albedo part only where the element is lit, cos ζ =
// P̂·û (m_ir and m_alb hold zeros for a source that is off).
SAILFORCE_SIMD_CLONES void weigh_exitance(double e_sun, double ux, double uy, double uz, NodeBatch& b, NodeSums& sum) {
  const int n = b.n;
  double s_ir = 0.0, s_alb = 0.0;
#pragma omp simd reduction(+ : s_ir, s_alb)
  for (int i = 0; i < n; ++i) {
    const double cz = std::max(0.0, b.px[i] * ux + b.py[i] * uy + b.pz[i] * uz);
    const double m_ir = b.m_ir[i];
    const double m_alb = e_sun * cz * b.m_alb[i];
    const double wl = b.w[i] * b.lz[i];
    s_ir += wl * m_ir;
    s_alb += wl * m_alb;
    b.wm[i] = b.w[i] * (m_ir + m_alb);
  }
  sum.infrared += s_ir;
  sum.albedo += s_alb;
}

// Pass C: Σ wm f_n, Σ wm f_l l̂ with l̂·n̂ = lz (n̂·r̂) + lx sin α⊕ (n̂ = (sin α⊕, 0, n̂·r̂)). The lit
// face's coefficients are read before the loop and blended by a 0/1 factor: GCC keeps a loop
// that selects between struct members scalar.
SAILFORCE_SIMD_CLONES void accumulate_response(const FacePair& faces, double ndr, double s, const NodeBatch& b,
                                               NodeSums& sum) {
  const radiation::FaceResponse& f = faces.front;
  const radiation::FaceResponse& k = faces.back;
  const double qf = f.specular_normal - f.transversal, qk = k.specular_normal - k.transversal;
  const double df = f.diffuse_normal, dk = k.diffuse_normal, ef = f.emission, ek = k.emission;
  const double tf = f.transversal, tk = k.transversal;
  const int n = b.n;
  const double* __restrict lx = b.lx, * __restrict ly = b.ly, * __restrict lz = b.lz, * __restrict wm = b.wm;
  double s_normal = 0.0, s_x = 0.0, s_y = 0.0, s_z = 0.0;
#pragma omp simd reduction(+ : s_normal, s_x, s_y, s_z)
  for (int i = 0; i < n; ++i) {
    const double u = lz[i] * ndr + lx[i] * s;
    const double front = u > 0.0 ? 1.0 : 0.0;
    const double quad = qk + front * (qf - qk), diff = dk + front * (df - dk);
    const double emis = ek + front * (ef - ek), trans = tk + front * (tf - tk);
    const double au = std::abs(u);
    const double fn = quad * u * au + diff * u + emis * au;
    const double fl = trans * au * wm[i];
    s_normal += wm[i] * fn;
    s_x += fl * lx[i];
    s_y += fl * ly[i];
    s_z += fl * lz[i];
  }
  sum.normal += s_normal;
  sum.photon_x += s_x;
  sum.photon_y += s_y;
  sum.photon_z += s_z;
}

// The rings' own set-up, for up to kRingBatch rings at a time in one vector pass (scalar, each
// ring's chain of sincos, square root, divisions and arccosines waits on their latencies): the ring
// position η and weight, the sphere crossing (sin β, cos β), the sail plane's cut ±ψ0 and the
// terminator's half-width ψ_t with their cos and sin.
constexpr int kRingBatch = 16;

struct RingBatch {
  alignas(64) double e0[kRingBatch], len[kRingBatch], t[kRingBatch], wt[kRingBatch];  // in: segment, rule
  alignas(64) double se[kRingBatch], ce[kRingBatch];                                  // sin η, cos η
  alignas(64) double sb[kRingBatch], cb[kRingBatch], d_omega[kRingBatch];             // sin β, cos β, dΩ/dψ
  alignas(64) double cos_psi0[kRingBatch], sin_psi0[kRingBatch], psi0[kRingBatch];    // sail-plane cut
  alignas(64) double ct[kRingBatch], st[kRingBatch], psi_t[kRingBatch];               // terminator cut
  // Flags as 0/1 doubles (a loop of doubles only is what the compiler vectorises).
  alignas(64) double seen[kRingBatch];       // the ring's line of sight meets the sphere
  alignas(64) double plane_cut[kRingBatch];  // the sail plane cuts the ring
  alignas(64) double dark[kRingBatch];       // the albedo is on and the whole ring is dark
  alignas(64) double term_cut[kRingBatch];   // the albedo is on and the terminator cuts the ring
};

struct RingConstants {
  double H, r, R, ndr, s, sin_psi_sun, uz;
  double plane_cuts, albedo_on;  // 0 or 1
};

// (Written for GCC's vectoriser: the constants read before the loop, selects between plain
// values; a conditional read of k, or std::min/max of a select, keeps the loop scalar.)
SAILFORCE_SIMD_CLONES void ring_setup(const RingConstants& k, int m, RingBatch& b) {
  const double albedo_on = k.albedo_on, plane_cuts = k.plane_cuts;
#pragma omp simd
  for (int j = 0; j < m; ++j) {
    // η = e0 + len (3t² − 2t³): smooth through the (η − η_cut)^{3/2} terms at the cuts and
    // the √(φ − η) of β(η) at the horizon.
    const double t = b.t[j];
    const double eta = b.e0[j] + b.len[j] * t * t * (3.0 - 2.0 * t);
    const double w_eta = b.len[j] * 6.0 * t * (1.0 - t) * b.wt[j];
    double se, ce;
    fast_sincos(eta, se, ce);
    // Line of sight from the sail hits the sphere at distance l; element P = (l sin η cos ψ,
    // l sin η sin ψ, r − l cos η), so sin β = l sin η/R, cos β = (r − l cos η)/R.
    const double disc = (k.H - se) * (k.H + se);
    const double seen = disc > 0.0 ? (se > 0.0 ? 1.0 : 0.0) : 0.0;
    const double l = k.r * (ce - std::sqrt(std::max(disc, 0.0)));
    const double sb = l * se / k.R, cb = (k.r - l * ce) / k.R;
    b.se[j] = se;
    b.ce[j] = ce;
    b.sb[j] = sb;
    b.cb[j] = cb;
    b.d_omega[j] = w_eta * se;  // dΩ = sin η dη dψ
    b.seen[j] = seen;
    // Sail plane: l̂·n̂ = u0 + u1 cos ψ = 0 at cos ψ0 = u0/(−u1), u0 = cos η n̂·r̂, −u1 = sin η sin α⊕
    // (k.plane_cuts is 0 where k.s is 0; a lane that is off may divide by zero: its value is
    // replaced).
    const double ratio = (ce * k.ndr) / (se * k.s);
    const double cos_psi0 = plane_cuts * seen > 0.0 ? ratio : 2.0;
    const double plane_cut = std::abs(cos_psi0) < 1.0 ? 1.0 : 0.0;
    b.plane_cut[j] = plane_cut;
    b.cos_psi0[j] = cos_psi0;
    b.psi0[j] = fast_acos(cos_psi0);
    b.sin_psi0[j] = std::sqrt(std::max(0.0, (1.0 - cos_psi0) * (1.0 + cos_psi0)));
    // Terminator: cos ζ = zc + amp cos(ψ − ψ_sun) with zc = cos β (û·r̂), amp = sin β sin ψ_sun.
    const double amp = sb * k.sin_psi_sun, zc = cb * k.uz;
    const double dark = zc <= -amp ? albedo_on : 0.0;
    const double cut = zc > -amp ? (zc < amp ? albedo_on : 0.0) : 0.0;
    const double q = -zc / amp;
    const double q0 = cut > 0.0 ? q : 0.0;
    const double ct = q0 < -1.0 ? -1.0 : (q0 > 1.0 ? 1.0 : q0);
    b.dark[j] = dark;
    b.term_cut[j] = cut;
    b.ct[j] = ct;
    b.st[j] = std::sqrt((1.0 - ct) * (1.0 + ct));
    b.psi_t[j] = fast_acos(ct);
  }
}

}  // namespace

GriddedPrp gridded_prp(const Eigen::Vector3d& r_gcrf_m, const Eigen::Vector3d& n_hat_gcrf,
                       const radiation::SailResponse& response, double a_c_mps2, const GriddedExitance& exitance,
                       const GriddedQuadrature& quadrature, double earth_radius_m) {
  const double R = earth_radius_m;
  const double r = r_gcrf_m.norm();
  if (!(r > R))
    throw std::domain_error("gridded PRP: sail at |r| = " + std::to_string(r) +
                            " m is not above the radiating sphere (R = " + std::to_string(R) + " m)");
  if (quadrature.scheme() == GriddedScheme::kCells)
    return detail::gridded_prp_cells(r_gcrf_m, n_hat_gcrf, response, a_c_mps2, exitance, quadrature, R);
  GriddedPrp out;
  const double H = R / r;
  const double k = std::sqrt((r - R) * (r + R)) / r;  // cos φ = sin γm, factored for H → 1
  out.h_ratio = H;

  // Cap frame: ẑ = r̂, x̂ along the in-plane part of n̂ itself (not of n̂_out), so the node layout
  // stays continuous when the sail turns edge-on and the faces swap (n̂·r̂ changes sign); then
  // l̂·n̂ = lz (n̂·r̂) − ρ sin α⊕ cos ψ with the signed n̂·r̂.
  const Eigen::Vector3d ez = r_gcrf_m / r;
  const Eigen::Vector3d& n = n_hat_gcrf;
  const double n_dot_r = n.dot(ez);
  out.front_in = n_dot_r >= 0.0;
  const Eigen::Vector3d in_plane = n - n_dot_r * ez;
  const double s = std::min(1.0, in_plane.norm());
  const double c = std::min(1.0, std::abs(n_dot_r));
  const double ndr = std::clamp(n_dot_r, -1.0, 1.0);
  out.cos_pca = c;
  out.sin_pca = s;
  Eigen::Vector3d ex;
  if (s > 1e-12) {
    ex = in_plane / in_plane.norm();
  } else {  // α⊕ = 0: any x̂ ⊥ r̂ (the sail plane never cuts the cap)
    const int i = std::abs(ez.x()) < 0.6 ? 0 : (std::abs(ez.y()) < 0.6 ? 1 : 2);
    Eigen::Vector3d e = Eigen::Vector3d::Zero();
    e[i] = 1.0;
    ex = (e - e.dot(ez) * ez).normalized();
  }
  const Eigen::Vector3d ey = ez.cross(ex);

  // Sources. The albedo part is skipped when the whole cap is dark (Ψ ≥ π/2 + γm, i.e.
  // cos Ψ ≤ −sin γm; Ψ is the Sun angle from r̂, cos Ψ = uz/|û|, sin Ψ = sin_psi_sun/|û|).
  const Eigen::Vector3d& sun = exitance.sun_hat_gcrf;
  const double ux = sun.dot(ex), uy = sun.dot(ey), uz = sun.dot(ez);
  const double sin_psi_sun = std::sqrt(ux * ux + uy * uy);
  const double psi_sun_rad = std::atan2(uy, ux);  // azimuth of the Sun
  const double u_norm = std::sqrt(sin_psi_sun * sin_psi_sun + uz * uz);
  const bool infrared_on = exitance.olr != nullptr;
  const bool albedo_on = exitance.albedo != nullptr && exitance.solar_flux_wpm2 > 0.0 && uz > -k * u_norm;
  const MapLookup olr = infrared_on ? MapLookup(*exitance.olr, exitance.olr_blend) : MapLookup();
  const MapLookup albedo = albedo_on ? MapLookup(*exitance.albedo, exitance.albedo_blend) : MapLookup();
  const double e_sun = exitance.solar_flux_wpm2;
  // Bilinear look-ups take the vector cell pass; OLR and albedo on one grid share its result.
  const bool cells_vectorised = (!infrared_on || olr.bilinear) && (!albedo_on || albedo.bilinear);
  const bool shared_cells = infrared_on && albedo_on && olr.same_grid(albedo);
  // The interleaved store, when it holds these maps and their month pairs agree.
  const InterleavedMonthMaps* inter = exitance.interleaved;
  const bool interleaved = infrared_on && inter != nullptr && detail::interleaved_kernel_available() &&
                           inter->holds(exitance.olr, exitance.albedo) &&
                           (!albedo_on || exitance.albedo_blend.month0 == exitance.olr_blend.month0);
  const float* quad = interleaved ? inter->quad_data(exitance.olr_blend.month0) : nullptr;
  const int quad_stride = interleaved ? inter->row_stride() : 0;
  const long quad_drow = olr.nlat > 1 ? quad_stride : 0;
  const double w_alb = albedo_on ? albedo.w1 : 0.0;
  // Scratch of the batches: every pass writes what the next one reads (no zeroing needed).
  NodeBatch batch;
  CellBatch cells_ir, cells_alb;
  const Eigen::Matrix3d& rot = exitance.rot_itrf_from_gcrf;
  const Eigen::Vector3d X = rot * ex, Y = rot * ey, Z = rot * ez;  // cap axes in ITRF

  const FacePair faces{response.front, response.back};

  // Rings are placed by the sail's nadir angle η ∈ [0, φ] (file comment), cut where the sail
  // plane (η_a = π/2 − α⊕, only when α⊕ + φ > π/2) and the terminator (β_t = |π/2 − Ψ|, seen at
  // tan η_t = H sin β_t/(1 − H cos β_t)) first reach a ring.
  const double phi = std::atan2(H, k);
  std::array<double, 4> eta_cut{0.0};
  int n_cut = 1;
  const bool plane_cuts = c < H;  // α⊕ + φ > π/2: both faces see the Earth
  if (plane_cuts) {
    const double eta_a = std::atan2(c, s);
    if (eta_a > 0.0 && eta_a < phi) eta_cut[n_cut++] = eta_a;
  }
  // sin β_t = |cos Ψ|, cos β_t = sin Ψ; β_t < γm ⇔ sin β_t < sin γm. A terminator through the
  // sub-sail point (cos Ψ at rounding level) cuts nothing: η_t ≤ 1e-12 rad would only add an empty
  // segment of rings.
  if (albedo_on) {
    const double sin_bt = std::abs(uz) / u_norm, cos_bt = sin_psi_sun / u_norm;
    const double eta_t = std::atan2(H * sin_bt, 1.0 - H * cos_bt);
    if (sin_bt < k && eta_t > 1e-12 && eta_t < phi) eta_cut[n_cut++] = eta_t;
  }
  sort_small(eta_cut, 1, n_cut);
  eta_cut[n_cut] = phi;
  out.beta_segments = n_cut;

  const GriddedResolution& res = quadrature.resolution();

  const RingConstants ring_k{
      H, r, R, ndr, s, sin_psi_sun, uz, plane_cuts && s > 0.0 ? 1.0 : 0.0, albedo_on ? 1.0 : 0.0};
  // cos, sin of the Sun's azimuth ψ_sun (only read where the terminator cuts a ring: sin Ψ > 0).
  const double cs_sun = sin_psi_sun > 0.0 ? ux / sin_psi_sun : 1.0, ss_sun = sin_psi_sun > 0.0 ? uy / sin_psi_sun : 0.0;
  alignas(64) double trapezoid_w[kBatch];
  std::fill_n(trapezoid_w, kBatch, kTwoPi / res.n_psi);
  RingBatch rings;

  // The passes over the gathered nodes (file comment at NodeBatch).
  NodeSums sums;
  const Eigen::Vector3d sun_itrf = rot * sun;
  const auto flush = [&]() {
    const int n = batch.n;
    if (n == 0) return;
    element_lat_lon_deg(n, batch.px, batch.py, batch.pz, batch.lat, batch.lon);
    if (!infrared_on) std::fill_n(batch.m_ir, n, 0.0);
    if (interleaved) {  // both maps in one read (albedo off: its values weighed with E_sun = 0)
      bilinear_cells(olr, quad_stride, n, batch.lat, batch.lon, cells_ir);
      bilinear_values_interleaved(quad, quad_drow, olr.w1, w_alb, cells_ir, n, batch.m_ir, batch.m_alb);
    } else if (cells_vectorised) {
      if (infrared_on && albedo_on && shared_cells) {
        bilinear_cells(olr, olr.nlon, n, batch.lat, batch.lon, cells_ir);
        bilinear_values2(olr, albedo, cells_ir, n, batch.m_ir, batch.m_alb);
      } else {
        if (infrared_on) {
          bilinear_cells(olr, olr.nlon, n, batch.lat, batch.lon, cells_ir);
          bilinear_values(olr, cells_ir, n, batch.m_ir);
        }
        if (albedo_on) {
          if (!shared_cells) bilinear_cells(albedo, albedo.nlon, n, batch.lat, batch.lon, cells_alb);
          bilinear_values(albedo, shared_cells ? cells_ir : cells_alb, n, batch.m_alb);
        }
      }
    } else {  // nearest-cell maps: the scalar look-up
      for (int i = 0; i < n; ++i) {
        if (infrared_on) batch.m_ir[i] = olr(batch.lat[i], batch.lon[i]);
        if (albedo_on) batch.m_alb[i] = albedo(batch.lat[i], batch.lon[i]);
      }
    }
    if (!albedo_on && !interleaved) std::fill_n(batch.m_alb, n, 0.0);
    weigh_exitance(albedo_on ? e_sun : 0.0, sun_itrf.x(), sun_itrf.y(), sun_itrf.z(), batch, sums);
    accumulate_response(faces, ndr, s, batch, sums);
    out.elements += n;
    batch.n = 0;
  };
  // Room in the batch for k more nodes besides the pending pairs (geom: their ring's).
  ArcPairs pending;
  const auto make_room_for = [&](const RingGeometry& geom, int k) {
    if (batch.n + 2 * pending.n + k <= kBatch) return;
    if (pending.n > 0) arc_node_pairs(geom, pending, batch);
    pending.n = 0;
    flush();
  };

  // One ring j of the set-up batch: its cuts in ψ, then its nodes into the batch. A dark ring's
  // albedo needs no test: its elements all have cos ζ ≤ 0.
  const auto ring = [&](int j) {
    if (rings.seen[j] == 0.0) return;
    if (!infrared_on && (!albedo_on || rings.dark[j] != 0.0)) return;  // nothing radiates on this ring
    const double se = rings.se[j], ce = rings.ce[j], sb = rings.sb[j], cb = rings.cb[j];
    const Eigen::Vector3d Xs = sb * X, Ys = sb * Y, Zc = cb * Z;
    const RingGeometry geom{{Xs.x(), Xs.y(), Xs.z()}, {Ys.x(), Ys.y(), Ys.z()}, {Zc.x(), Zc.y(), Zc.z()}, se, ce,
                            rings.d_omega[j]};
    const auto make_room = [&](int k) { make_room_for(geom, k); };

    // Cuts in ψ: sail plane at ±ψ0, terminator at ψ_sun ± ψ_t, each with its cos and sin (known
    // algebraically: the arcs' mid-points follow without trigonometry).
    std::array<PsiCut, 5> psi_cut;
    int n_psi_cut = 0;
    if (rings.plane_cut[j] != 0.0) {
      const double psi0 = rings.psi0[j], cos_psi0 = rings.cos_psi0[j], sin_psi0 = rings.sin_psi0[j];
      psi_cut[n_psi_cut++] = {psi0, cos_psi0, sin_psi0};
      psi_cut[n_psi_cut++] = {kTwoPi - psi0, cos_psi0, -sin_psi0};
    }
    if (rings.term_cut[j] != 0.0) {
      const double ct = rings.ct[j], st = rings.st[j], psi_t = rings.psi_t[j];
      for (double sgn : {-1.0, 1.0}) {
        double a = psi_sun_rad + sgn * psi_t;
        a -= kTwoPi * std::floor(a / kTwoPi);
        psi_cut[n_psi_cut++] = {a, cs_sun * ct - sgn * ss_sun * st, ss_sun * ct + sgn * cs_sun * st};
      }
    }

    // Node counts per arc are rounded (not ceil'ed): at edge-on the two arcs of a cut ring swap
    // lengths about π and keep equal counts, so the sum stays continuous there.
    if (n_psi_cut == 0) {  // smooth periodic ring: trapezoid rule on the precomputed table
      const double* cs = quadrature.ring_cos().data();
      const double* sn = quadrature.ring_sin().data();
      for (int j0 = 0; j0 < res.n_psi;) {
        make_room(1);
        const int take = std::min(kBatch - batch.n, res.n_psi - j0);
        ring_nodes(geom, take, cs + j0, sn + j0, trapezoid_w, batch);
        j0 += take;
      }
      return;
    }
    for (int i = 1; i < n_psi_cut; ++i)  // ascending ψ (at most 4 cuts)
      for (int k2 = i; k2 > 0 && psi_cut[k2 - 1].psi > psi_cut[k2].psi; --k2) std::swap(psi_cut[k2 - 1], psi_cut[k2]);
    psi_cut[n_psi_cut] = {psi_cut[0].psi + kTwoPi, psi_cut[0].c, psi_cut[0].s};
    for (int a = 0; a < n_psi_cut; ++a) {
      const PsiCut &p0 = psi_cut[a], &p1 = psi_cut[a + 1];
      const double arc = p1.psi - p0.psi;
      if (!(arc > 0.0)) continue;
      const int want_psi = std::max(kMinNodesPerPiece, static_cast<int>(std::lround(res.n_psi * arc / kTwoPi)));
      const GriddedQuadrature::Rule& rule_p = quadrature.rule_at_least(want_psi);
      // Mid-point ψ0 + arc/2 from the cuts' cos and sin: cos(arc/2) and sin(arc/2) ≥ 0, the
      // larger by its half-angle root (well conditioned there) and the other from
      // sin arc = 2 sin(arc/2) cos(arc/2).
      const double cos_arc = p1.c * p0.c + p1.s * p0.s, sin_arc = p1.s * p0.c - p1.c * p0.s;
      double ch, sh;
      if (cos_arc >= 0.0) {  // arc/2 within π/4 of 0 or π: |cos(arc/2)| ≥ √½
        ch = (arc < kPi ? 1.0 : -1.0) * std::sqrt(0.5 * (1.0 + cos_arc));
        sh = 0.5 * sin_arc / ch;
      } else {  // arc/2 within π/4 of π/2: sin(arc/2) ≥ √½
        sh = std::sqrt(0.5 * (1.0 - cos_arc));
        ch = 0.5 * sin_arc / sh;
      }
      const double cm = p0.c * ch - p0.s * sh, sm = p0.s * ch + p0.c * sh;
      const int n_arc = static_cast<int>(rule_p.t.size()), half = n_arc / 2;
      const double dw = geom.d_omega * arc;
      for (int i0 = 0; i0 < half;) {  // the nodes i and their mirrors n_arc − 1 − i
        int free_pairs = (kBatch - batch.n) / 2 - pending.n;
        if (free_pairs <= 0) {
          make_room(2);
          free_pairs = kBatch / 2;
        }
        const int take = std::min(free_pairs, half - i0);
        add_pairs(arc, cm, sm, dw, rule_p.t.data() + i0, rule_p.w.data() + i0, take, pending);
        i0 += take;
      }
      if (n_arc % 2 == 1) {  // the middle node, t = 1/2: ψ = ψ_mid
        make_room(1);
        const double w_mid = arc * rule_p.w[half];  // ring_nodes applies dΩ/dψ
        ring_nodes(geom, 1, &cm, &sm, &w_mid, batch);
      }
    }
    arc_node_pairs(geom, pending, batch);
    pending.n = 0;
  };

  // The rings in order, segment by segment, set up kRingBatch at a time.
  int n_rings = 0;
  const auto run_rings = [&] {
    ring_setup(ring_k, n_rings, rings);
    for (int j = 0; j < n_rings; ++j) ring(j);
    n_rings = 0;
  };
  for (int seg = 0; seg < n_cut; ++seg) {
    const double e0 = eta_cut[seg], len = eta_cut[seg + 1] - e0;
    if (!(len > 0.0)) continue;
    const int want = std::max(kMinNodesPerPiece, static_cast<int>(std::lround(res.n_beta * len / phi)));
    const GriddedQuadrature::Rule& rule_b = quadrature.rule_at_least(want);
    for (std::size_t ib = 0; ib < rule_b.t.size(); ++ib) {
      rings.e0[n_rings] = e0;
      rings.len[n_rings] = len;
      rings.t[n_rings] = rule_b.t[ib];
      rings.wt[n_rings] = rule_b.w[ib];
      if (++n_rings == kRingBatch) run_rings();
    }
  }
  if (n_rings > 0) run_rings();
  flush();
  // Σ M F ΔΩ/(π c σ), 1/(cσ) = a_c/(2 S_sun).
  const double scale = a_c_mps2 / (2.0 * kSolarFlux1Au_wpm2 * kPi);
  out.acceleration_mps2 = scale * (sums.normal * n + sums.photon_x * ex + sums.photon_y * ey + sums.photon_z * ez);
  out.irradiance_albedo_wpm2 = sums.albedo / kPi;
  out.irradiance_infrared_wpm2 = sums.infrared / kPi;
  return out;
}

}  // namespace sailforce::earth
