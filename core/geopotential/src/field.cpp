#include <array>
#include <cmath>
#include <sailforce/geopotential/field.hpp>
#include <stdexcept>
#include <utility>

namespace sailforce::geopotential {

SphericalHarmonicField::SphericalHarmonicField(const FieldCoefficients& c)
    : n_max_(c.max_degree),
      m_max_(std::min(c.max_degree, c.max_order)),
      radius_m_(c.radius_m),
      gm_m3ps2_(c.gm_m3ps2),
      f_(c.max_degree + 1) {
  if (n_max_ < 0 || n_max_ > kMaxFieldDegree || m_max_ < 0)
    throw std::invalid_argument("SphericalHarmonicField: degree/order outside 0 ≤ order ≤ degree ≤ 180");
  const std::size_t size = tri_index(n_max_, n_max_) + 1;
  if (c.c.size() < size || c.s.size() < size)
    throw std::invalid_argument("SphericalHarmonicField: fewer coefficients than the degree needs");
  if (!(radius_m_ > 0.0) || !(gm_m3ps2_ > 0.0))
    throw std::invalid_argument("SphericalHarmonicField: R and GM must be > 0");
  c_.assign(c.c.begin(), c.c.begin() + size);
  s_.assign(c.s.begin(), c.s.begin() + size);
  terms_begin_.assign(m_max_ + 2, 0);
  for (int m = 0; m <= m_max_; ++m) {
    terms_begin_[m] = static_cast<int>(terms_.size());
    for (int n = std::max(2, m); n <= n_max_; ++n) {
      // Ratios of the normalisation N_nm = √((2−δ_m0)(2n+1)(n−m)!/(n+m)!) that turn the
      // unnormalised Montenbruck–Gill terms C_nm V_{n+1,m±1}, C_nm V_{n+1,m} into C̄_nm V̄_{…}.
      const double nn = n, mm = m, k = (2 * nn + 1) / (2 * nn + 3);
      Term t{c_[tri_index(n, m)], s_[tri_index(n, m)], 0.0, 0.0, 0.0};
      if (m == 0) {
        t.g_plus = std::sqrt(k * (nn + 1) * (nn + 2) / 2.0);  // N_n0 / N_{n+1,1}
        t.g_z = (nn + 1) * std::sqrt(k);                      // (n+1) N_n0 / N_{n+1,0}
      } else {
        t.g_plus = std::sqrt(k * (nn + mm + 1) * (nn + mm + 2));  // N_nm / N_{n+1,m+1}
        t.g_minus =
            std::sqrt((m == 1 ? 2.0 : 1.0) * k * (nn - mm + 1) * (nn - mm + 2));  // (n−m+2)(n−m+1) N_nm / N_{n+1,m−1}
        t.g_z = std::sqrt(k * (nn + mm + 1) * (nn - mm + 1));                     // (n−m+1) N_nm / N_{n+1,m}
      }
      terms_.push_back(t);
    }
  }
  terms_begin_[m_max_ + 1] = static_cast<int>(terms_.size());
  rec_begin_.assign(m_max_ + 3, 0);
  for (int k = 0; k <= m_max_ + 1; ++k) {
    rec_begin_[k] = static_cast<int>(rec_.size());
    for (int n = k + 1; n <= n_max_ + 1; ++n) rec_.push_back({f_.a[tri_index(n, k)], f_.b[tri_index(n, k)]});
  }
  rec_begin_[m_max_ + 2] = static_cast<int>(rec_.size());
}

namespace {
using Column = std::array<double, kMaxFieldDegree + 2>;  // V̄_{n,k} or W̄_{n,k}, n = 0 … N + 1

// Column k of V̄ and W̄ from its sectoral value (diag_v, diag_w) = (V̄_kk, W̄_kk) by
// V̄_nk = a_nk z̃ V̄_{n−1,k} − b_nk ρ̃ V̄_{n−2,k}, z̃ = zR/r², ρ̃ = R²/r² (same for W̄).
template <class Recursion>
void fill_column(const Recursion* rec, int k, int n_top, double diag_v, double diag_w, double zt, double rho, Column& v,
                 Column& w) {
  v[k] = diag_v;
  w[k] = diag_w;
  double v2 = 0.0, w2 = 0.0, v1 = diag_v, w1 = diag_w;
  for (int n = k + 1; n <= n_top; ++n) {
    const double a = rec[n - k - 1].a * zt, b = rec[n - k - 1].b * rho;
    const double vn = a * v1 - b * v2, wn = a * w1 - b * w2;
    v[n] = vn;
    w[n] = wn;
    v2 = v1;
    w2 = w1;
    v1 = vn;
    w1 = wn;
  }
}
}  // namespace

Eigen::Vector3d SphericalHarmonicField::acceleration_body_mps2(const Eigen::Vector3d& r_m) const {
  if (n_max_ < 2) return Eigen::Vector3d::Zero();
  const double r2 = r_m.squaredNorm();
  const double R = radius_m_;
  const double xt = r_m.x() * R / r2, yt = r_m.y() * R / r2, zt = r_m.z() * R / r2, rho = R * R / r2;
  const int n_top = n_max_ + 1;  // the acceleration of degree n needs V̄ of degree n + 1

  Column cols[6];  // (V̄, W̄) of orders m − 1, m, m + 1, rotated through
  Column *v_prev = &cols[0], *w_prev = &cols[1], *v_cur = &cols[2], *w_cur = &cols[3], *v_next = &cols[4],
         *w_next = &cols[5];
  fill_column(rec_.data() + rec_begin_[0], 0, n_top, R / std::sqrt(r2), 0.0, zt, rho, *v_cur, *w_cur);

  double ax = 0.0, ay = 0.0, az = 0.0;
  for (int m = 0; m <= m_max_; ++m) {
    // Column m + 1 from the sectoral recursion V̄_{m+1,m+1} = s_{m+1} (x̃ V̄_mm − ỹ W̄_mm), …
    const double s = f_.sectoral[m + 1];
    fill_column(rec_.data() + rec_begin_[m + 1], m + 1, n_top, s * (xt * (*v_cur)[m] - yt * (*w_cur)[m]),
                s * (xt * (*w_cur)[m] + yt * (*v_cur)[m]), zt, rho, *v_next, *w_next);
    const Term* term = terms_.data() + terms_begin_[m];
    for (int n = std::max(2, m); n <= n_max_; ++n, ++term) {
      const double c = term->c, sn = term->s;
      if (m == 0) {
        ax -= c * term->g_plus * (*v_next)[n + 1];
        ay -= c * term->g_plus * (*w_next)[n + 1];
        az -= c * term->g_z * (*v_cur)[n + 1];
      } else {
        const double vp = (*v_next)[n + 1], wp = (*w_next)[n + 1];  // order m + 1
        const double vm = (*v_prev)[n + 1], wm = (*w_prev)[n + 1];  // order m − 1
        ax += 0.5 * (-term->g_plus * (c * vp + sn * wp) + term->g_minus * (c * vm + sn * wm));
        ay += 0.5 * (-term->g_plus * (c * wp - sn * vp) + term->g_minus * (-c * wm + sn * vm));
        az -= term->g_z * (c * (*v_cur)[n + 1] + sn * (*w_cur)[n + 1]);
      }
    }
    std::swap(v_prev, v_cur);
    std::swap(w_prev, w_cur);
    std::swap(v_cur, v_next);
    std::swap(w_cur, w_next);
  }
  const double k = gm_m3ps2_ / (R * R);
  return {k * ax, k * ay, k * az};
}

double SphericalHarmonicField::potential_m2ps2(const Eigen::Vector3d& r_m) const {
  if (n_max_ < 2) return 0.0;
  const double r = r_m.norm();
  const double t = r_m.z() / r;
  const double lambda = std::atan2(r_m.y(), r_m.x());
  std::vector<double> p;
  const LegendreFactors& f = f_;  // degree N + 1 ≥ N: its first rows are the degree-N factors
  fully_normalized_legendre(f, t, p);
  double sum = 0.0;
  for (int n = n_max_; n >= 2; --n) {
    double inner = 0.0;
    for (int m = 0; m <= std::min(n, m_max_); ++m) {
      const int i = tri_index(n, m);
      inner += p[i] * (c_[i] * std::cos(m * lambda) + s_[i] * std::sin(m * lambda));
    }
    sum += std::pow(radius_m_ / r, n) * inner;
  }
  return gm_m3ps2_ / r * sum;
}

}  // namespace sailforce::geopotential
