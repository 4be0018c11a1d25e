#include "render/dot_samples.hpp"

#if defined(__x86_64__) && defined(__SSE2__)
#include <immintrin.h>
#define HIBRE_RENDER_X86 1
#endif

namespace hibre::render::detail {

namespace {

int inside_scalar(const double* hx, const double* hy, const double* hz, int k, int n, double cx, double cy,
                  double r2) {
  int inside = 0;
  for (; k < n; ++k) {
    if (!(hz[k] > 0)) continue;
    const double a = hx[k] / hz[k] - cx, b = hy[k] / hz[k] - cy;
    inside += (a * a + b * b <= r2);
  }
  return inside;
}

#ifdef HIBRE_RENDER_X86
// AVX2 only (SSE2's 2 lanes gain little here: without AVX2, the scalar
// loop). Ordered comparisons: a NaN is outside, as in the scalar loop.
__attribute__((target("avx2"))) int inside_avx2(const double* hx, const double* hy, const double* hz, int n,
                                                double cx, double cy, double r2) {
  const __m256d vcx = _mm256_set1_pd(cx), vcy = _mm256_set1_pd(cy), vr2 = _mm256_set1_pd(r2);
  const __m256d zero = _mm256_setzero_pd();
  int inside = 0, k = 0;
  for (; k + 3 < n; k += 4) {
    const __m256d z = _mm256_loadu_pd(hz + k);
    const __m256d a = _mm256_sub_pd(_mm256_div_pd(_mm256_loadu_pd(hx + k), z), vcx);
    const __m256d b = _mm256_sub_pd(_mm256_div_pd(_mm256_loadu_pd(hy + k), z), vcy);
    const __m256d d = _mm256_add_pd(_mm256_mul_pd(a, a), _mm256_mul_pd(b, b));
    const __m256d in = _mm256_and_pd(_mm256_cmp_pd(z, zero, _CMP_GT_OQ), _mm256_cmp_pd(d, vr2, _CMP_LE_OQ));
    inside += __builtin_popcount(static_cast<unsigned>(_mm256_movemask_pd(in)));
  }
  return inside + inside_scalar(hx, hy, hz, k, n, cx, cy, r2);
}
#endif

}  // namespace

int samples_inside_with(Kernel k, const double* hx, const double* hy, const double* hz, int n, double cx,
                        double cy, double r2) {
#ifdef HIBRE_RENDER_X86
  if (k == Kernel::avx2) return inside_avx2(hx, hy, hz, n, cx, cy, r2);
#endif
  (void)k;
  return inside_scalar(hx, hy, hz, 0, n, cx, cy, r2);
}

int samples_inside(const double* hx, const double* hy, const double* hz, int n, double cx, double cy, double r2) {
  return samples_inside_with(best_kernel(), hx, hy, hz, n, cx, cy, r2);
}

}  // namespace hibre::render::detail
