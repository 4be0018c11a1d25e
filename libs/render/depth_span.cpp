#include "render/depth_span.hpp"

#if defined(__x86_64__) && defined(__SSE2__)
#include <immintrin.h>
#define HIBRE_RENDER_X86 1
#endif

namespace hibre::render::detail {

void depth_span_scalar(float* z, uint8_t* g, uint16_t* id, int j0, int j1, double A, double row, uint8_t gray,
                       uint16_t plate_id) {
  for (int j = j0; j <= j1; ++j) {
    const float iz = static_cast<float>(A * j + row);
    if (iz > z[j]) {
      z[j] = iz;
      g[j] = gray;
      id[j] = plate_id;
    }
  }
}

#ifdef HIBRE_RENDER_X86
namespace {

// 8 pixels a step; the masks of the 32-bit depth lanes are packed to 16 and
// 8 bits for the plate ids and the grays. A step where the surface is behind
// at all 8 pixels (a hidden face) stores nothing.
__attribute__((target("avx2"))) void span_avx2(float* z, uint8_t* g, uint16_t* id, int j0, int j1, double A,
                                               double row, uint8_t gray, uint16_t plate_id) {
  const __m256d a = _mm256_set1_pd(A), r = _mm256_set1_pd(row), eight = _mm256_set1_pd(8.0);
  const __m128i gv = _mm_set1_epi8(static_cast<char>(gray));
  const __m128i iv = _mm_set1_epi16(static_cast<short>(plate_id));
  __m256d jlo = _mm256_set_pd(j0 + 3.0, j0 + 2.0, j0 + 1.0, j0);
  __m256d jhi = _mm256_add_pd(jlo, _mm256_set1_pd(4.0));
  int j = j0;
  for (; j + 7 <= j1; j += 8) {
    const __m128 lo = _mm256_cvtpd_ps(_mm256_add_pd(_mm256_mul_pd(a, jlo), r));
    const __m128 hi = _mm256_cvtpd_ps(_mm256_add_pd(_mm256_mul_pd(a, jhi), r));
    jlo = _mm256_add_pd(jlo, eight);
    jhi = _mm256_add_pd(jhi, eight);
    const __m256 iz = _mm256_set_m128(hi, lo);
    const __m256 zv = _mm256_loadu_ps(z + j);
    const __m256 m = _mm256_cmp_ps(iz, zv, _CMP_GT_OQ);
    if (_mm256_movemask_ps(m) == 0) continue;
    _mm256_storeu_ps(z + j, _mm256_blendv_ps(zv, iz, m));
    const __m256i mi = _mm256_castps_si256(m);
    const __m128i m16 = _mm_packs_epi32(_mm256_castsi256_si128(mi), _mm256_extracti128_si256(mi, 1));
    auto* ids = reinterpret_cast<__m128i*>(id + j);
    _mm_storeu_si128(ids, _mm_blendv_epi8(_mm_loadu_si128(ids), iv, m16));
    const __m128i m8 = _mm_packs_epi16(m16, m16);
    auto* grays = reinterpret_cast<__m128i*>(g + j);
    _mm_storel_epi64(grays, _mm_blendv_epi8(_mm_loadl_epi64(grays), gv, m8));
  }
  depth_span_scalar(z, g, id, j, j1, A, row, gray, plate_id);
}

// The same with SSE2 (every x86-64): two 2-double halves per 4 pixels.
__m128 inverse_depths(__m128d a, __m128d r, __m128d jlo, __m128d jhi) {
  return _mm_movelh_ps(_mm_cvtpd_ps(_mm_add_pd(_mm_mul_pd(a, jlo), r)),
                       _mm_cvtpd_ps(_mm_add_pd(_mm_mul_pd(a, jhi), r)));
}
__m128 select(__m128 mask, __m128 yes, __m128 no) { return _mm_or_ps(_mm_and_ps(mask, yes), _mm_andnot_ps(mask, no)); }
__m128i select(__m128i mask, __m128i yes, __m128i no) {
  return _mm_or_si128(_mm_and_si128(mask, yes), _mm_andnot_si128(mask, no));
}

void span_sse2(float* z, uint8_t* g, uint16_t* id, int j0, int j1, double A, double row, uint8_t gray,
               uint16_t plate_id) {
  const __m128d a = _mm_set1_pd(A), r = _mm_set1_pd(row), eight = _mm_set1_pd(8.0);
  const __m128i gv = _mm_set1_epi8(static_cast<char>(gray));
  const __m128i iv = _mm_set1_epi16(static_cast<short>(plate_id));
  __m128d j01 = _mm_set_pd(j0 + 1.0, j0), j23 = _mm_set_pd(j0 + 3.0, j0 + 2.0);
  __m128d j45 = _mm_set_pd(j0 + 5.0, j0 + 4.0), j67 = _mm_set_pd(j0 + 7.0, j0 + 6.0);
  int j = j0;
  for (; j + 7 <= j1; j += 8) {
    const __m128 iz0 = inverse_depths(a, r, j01, j23), iz1 = inverse_depths(a, r, j45, j67);
    j01 = _mm_add_pd(j01, eight);
    j23 = _mm_add_pd(j23, eight);
    j45 = _mm_add_pd(j45, eight);
    j67 = _mm_add_pd(j67, eight);
    const __m128 z0 = _mm_loadu_ps(z + j), z1 = _mm_loadu_ps(z + j + 4);
    const __m128 m0 = _mm_cmpgt_ps(iz0, z0), m1 = _mm_cmpgt_ps(iz1, z1);
    if ((_mm_movemask_ps(m0) | _mm_movemask_ps(m1)) == 0) continue;
    _mm_storeu_ps(z + j, select(m0, iz0, z0));
    _mm_storeu_ps(z + j + 4, select(m1, iz1, z1));
    const __m128i m16 = _mm_packs_epi32(_mm_castps_si128(m0), _mm_castps_si128(m1));
    auto* ids = reinterpret_cast<__m128i*>(id + j);
    _mm_storeu_si128(ids, select(m16, iv, _mm_loadu_si128(ids)));
    const __m128i m8 = _mm_packs_epi16(m16, m16);
    auto* grays = reinterpret_cast<__m128i*>(g + j);
    _mm_storel_epi64(grays, select(m8, gv, _mm_loadl_epi64(grays)));
  }
  depth_span_scalar(z, g, id, j, j1, A, row, gray, plate_id);
}

}  // namespace
#endif

bool has_kernel(Kernel k) {
#ifdef HIBRE_RENDER_X86
  // Asked once; a function-local static, so never before libgcc has looked at the CPU.
  static const bool avx2 = [] {
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx2") != 0;
  }();
  return k != Kernel::avx2 || avx2;
#else
  return k == Kernel::scalar;
#endif
}

void depth_span_with(Kernel k, float* z, uint8_t* g, uint16_t* id, int j0, int j1, double A, double row,
                     uint8_t gray, uint16_t plate_id) {
#ifdef HIBRE_RENDER_X86
  if (k == Kernel::avx2) return span_avx2(z, g, id, j0, j1, A, row, gray, plate_id);
  if (k == Kernel::sse2) return span_sse2(z, g, id, j0, j1, A, row, gray, plate_id);
#endif
  depth_span_scalar(z, g, id, j0, j1, A, row, gray, plate_id);
}

Kernel best_kernel() {
  static const Kernel best = has_kernel(Kernel::avx2)   ? Kernel::avx2
                             : has_kernel(Kernel::sse2) ? Kernel::sse2
                                                        : Kernel::scalar;
  return best;
}

void depth_span(float* z, uint8_t* g, uint16_t* id, int j0, int j1, double A, double row, uint8_t gray,
                uint16_t plate_id) {
  depth_span_with(best_kernel(), z, g, id, j0, j1, A, row, gray, plate_id);
}

}  // namespace hibre::render::detail
