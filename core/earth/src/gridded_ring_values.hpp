#pragma once
// Internal: the ring quadrature's node batches and its AVX2 look-up of the interleaved OLR +
// albedo store (InterleavedMonthMaps; tests/prp_gridded/test_gridded_interleaved.cpp checks it
// against MapLookup).

#include "gridded_fastmath.hpp"

#include <algorithm>

namespace sailforce::earth::detail {

// Nodes per batch of the ring passes (gridded_prp.cpp).
constexpr int kBatch = 64;

// Bilinear cells of a batch for one map: corner index k (row r0, column c0), the column step to
// the next corner (1, or 1 − nlon across the seam) and the weights; the same index rules as
// MapLookup (wrap in longitude, clamp at the outer row centres). The integer clamps keep every
// index inside the grid whatever the input (a NaN converts to INT_MIN, clamped to 0).
struct CellBatch {
  alignas(64) int k[kBatch];
  alignas(64) int dc[kBatch];
  alignas(64) double wr[kBatch];
  alignas(64) double wc[kBatch];
};

#if SAILFORCE_X86_KERNELS
inline bool have_avx2_fma() {
  static const bool yes = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  return yes;
}
#endif

// Pass B on the interleaved store (InterleavedMonthMaps), on x86-64 CPUs with AVX2 and FMA:
// per node the two rows' corner pairs, 8 floats each ([OLR m0, OLR m1, albedo m0, albedo m1] of
// columns c0 and c0 + 1), one read per row; four nodes at a time, the rows' floats transposed to
// one vector per quantity and corner, then converted and weighted as 4-wide doubles (no
// gathers), the corners in the order of bilinear_at. Elsewhere the maps are read apart (a
// portable loop over the interleaved store measured 3 % slower than that without AVX2).
inline bool interleaved_kernel_available() {
#if SAILFORCE_X86_KERNELS
  return have_avx2_fma();
#else
  return false;
#endif
}

#if SAILFORCE_X86_KERNELS
// Four rows of 8 floats (one per node) → for each quantity q one vector [q of c0 for the 4
// nodes | q of c1 for the 4 nodes] (the 4 × 4 transpose within each 128-bit half).
__attribute__((target("avx2,fma"))) inline void transpose_rows(const __m256 (&x)[4], __m256 (&t)[4]) {
  const __m256 lo01 = _mm256_unpacklo_ps(x[0], x[1]), lo23 = _mm256_unpacklo_ps(x[2], x[3]);
  const __m256 hi01 = _mm256_unpackhi_ps(x[0], x[1]), hi23 = _mm256_unpackhi_ps(x[2], x[3]);
  t[0] = _mm256_shuffle_ps(lo01, lo23, 0x44);
  t[1] = _mm256_shuffle_ps(lo01, lo23, 0xEE);
  t[2] = _mm256_shuffle_ps(hi01, hi23, 0x44);
  t[3] = _mm256_shuffle_ps(hi01, hi23, 0xEE);
}

__attribute__((target("avx2,fma"))) inline void interleaved_values_avx2(const float* __restrict quad, long drow,
                                                                        double w_ir, double w_alb, const CellBatch& c,
                                                                        int n, double* __restrict v_ir,
                                                                        double* __restrict v_alb) {
  const __m256d one = _mm256_set1_pd(1.0), wi = _mm256_set1_pd(w_ir), wa = _mm256_set1_pd(w_alb);
  const __m256i lane = _mm256_set_epi64x(3, 2, 1, 0);
  for (int i = 0; i < n; i += 4) {
    // The last group may run past n (never past kBatch): its extra lanes read node n − 1's cell
    // with zero weights and write values nobody reads.
    const __m256i live = _mm256_cmpgt_epi64(_mm256_set1_epi64x(n - i), lane);
    const __m256d wr = _mm256_maskload_pd(c.wr + i, live), wc = _mm256_maskload_pd(c.wc + i, live);
    const __m256d ur = _mm256_sub_pd(one, wr), uc = _mm256_sub_pd(one, wc);
    const __m256d p00 = _mm256_mul_pd(ur, uc), p01 = _mm256_mul_pd(ur, wc), p10 = _mm256_mul_pd(wr, uc),
                  p11 = _mm256_mul_pd(wr, wc);
    __m256 row0[4], row1[4];
    for (int j = 0; j < 4; ++j) {
      const float* a = quad + 4L * c.k[std::min(i + j, n - 1)];
      row0[j] = _mm256_loadu_ps(a);
      row1[j] = _mm256_loadu_ps(a + 4 * drow);
    }
    __m256 t0[4], t1[4];
    transpose_rows(row0, t0);
    transpose_rows(row1, t1);
    __m256d v[4];
    for (int q = 0; q < 4; ++q) {
      const __m256d c00 = _mm256_cvtps_pd(_mm256_castps256_ps128(t0[q]));
      const __m256d c01 = _mm256_cvtps_pd(_mm256_extractf128_ps(t0[q], 1));
      const __m256d c10 = _mm256_cvtps_pd(_mm256_castps256_ps128(t1[q]));
      const __m256d c11 = _mm256_cvtps_pd(_mm256_extractf128_ps(t1[q], 1));
      v[q] = _mm256_fmadd_pd(p11, c11, _mm256_fmadd_pd(p10, c10, _mm256_fmadd_pd(p01, c01, _mm256_mul_pd(p00, c00))));
    }
    _mm256_storeu_pd(v_ir + i, _mm256_fmadd_pd(wi, _mm256_sub_pd(v[1], v[0]), v[0]));
    _mm256_storeu_pd(v_alb + i, _mm256_fmadd_pd(wa, _mm256_sub_pd(v[3], v[2]), v[2]));
  }
}
#endif

// Pass B on the interleaved store where interleaved_kernel_available() (elsewhere it does
// nothing). v_ir and v_alb hold kBatch values: the last group of four may write past n.
inline void bilinear_values_interleaved(const float* __restrict quad, long drow, double w_ir, double w_alb,
                                        const CellBatch& c, int n, double* __restrict v_ir, double* __restrict v_alb) {
#if SAILFORCE_X86_KERNELS
  interleaved_values_avx2(quad, drow, w_ir, w_alb, c, n, v_ir, v_alb);
#else
  (void)quad, (void)drow, (void)w_ir, (void)w_alb, (void)c, (void)n, (void)v_ir, (void)v_alb;
#endif
}

}  // namespace sailforce::earth::detail
