#pragma once
// Internal to the renderer: the dots' supersampling, the count of a pixel's
// samples inside a dot (dots.cpp), vectorized as the depth spans are.
#include "render/depth_span.hpp"

namespace hibre::render::detail {

// How many of the n samples k, homogeneous plate points (hx[k], hy[k],
// hz[k]), have hz > 0 and (hx/hz - cx)^2 + (hy/hz - cy)^2 <= r2: each
// computed as written (two divisions, no FMA), so every kernel counts the
// same. Vectorized with AVX2 only (Kernel::sse2 runs the scalar loop).
int samples_inside(const double* hx, const double* hy, const double* hz, int n, double cx, double cy, double r2);
int samples_inside_with(Kernel k, const double* hx, const double* hy, const double* hz, int n, double cx,
                        double cy, double r2);

}  // namespace hibre::render::detail
