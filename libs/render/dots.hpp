#pragma once
// Internal to the renderer: anti-aliased dots on a plate already drawn.
#include <cstdint>

#include "render/raster.hpp"
#include "render/scene.hpp"

namespace hibre::render::detail {

// Darkens, by the dot's exact area coverage, the pixels where `plate` (id
// `plate_id` in the buffer) is the visible surface. Dots are printed on the
// front face only (+z_local toward the viewer). `supersampling` samples per
// axis resolve the pixels that straddle a dot's edge; fully covered or
// uncovered pixels are decided without sampling.
void draw_plate_dots(const Target& t, const Camera& cam, const Plate& plate, uint16_t plate_id,
                     int supersampling);

}  // namespace hibre::render::detail
