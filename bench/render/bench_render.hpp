#pragma once
// Rendering benchmark: frames/s at 640x480 on the typical scene
// (scene_builders.hpp) along a short camera path, beside ViSP's
// vpImageSimulator rendering the same scene in the same run; and the PNG
// encoding (libs/image_codec, as hibre-sim sends frames) and decoding (as the
// trackers read them) of those frames.
#include "report/report.hpp"

namespace hibre::render {

void bench_render(hibre::bench::Report& report);

}  // namespace hibre::render
