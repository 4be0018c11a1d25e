#pragma once
// Internal to the renderer: the depth test of one row's span of a planar
// surface, the renderer's inner loop (most of a frame's time).
#include <cstdint>

namespace hibre::render::detail {

// For every pixel j in [j0, j1] of a row: the surface's 1/z there is
// float(A * j + row) (computed in double, as written: the frames do not
// depend on how the loop is run), and where it is greater than z[j] the
// pixel takes it, `gray` and `plate_id`. Vectorized (AVX2 where the CPU has
// it, else SSE2; scalar elsewhere) with the same IEEE operations in the same
// order, hence the same frames bit for bit: no FMA (it rounds once, not
// twice), no incremental 1/z (its rounding drifts).
void depth_span(float* z, uint8_t* g, uint16_t* id, int j0, int j1, double A, double row, uint8_t gray,
                uint16_t plate_id);

// The renderer's vector kernels (here and the dots' samples, dots.hpp),
// for the tests (each against the scalar loop, the reference).
enum class Kernel { scalar, sse2, avx2 };
bool has_kernel(Kernel k);  // whether this build and CPU can run it
Kernel best_kernel();       // the fastest this build and CPU can run
void depth_span_with(Kernel k, float* z, uint8_t* g, uint16_t* id, int j0, int j1, double A, double row,
                     uint8_t gray, uint16_t plate_id);
void depth_span_scalar(float* z, uint8_t* g, uint16_t* id, int j0, int j1, double A, double row, uint8_t gray,
                       uint16_t plate_id);

}  // namespace hibre::render::detail
