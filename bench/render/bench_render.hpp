#pragma once
// Rendering benchmark: frames/s at 640x480 on the typical scene
// (scene_builders.hpp) along a short camera path, beside ViSP's
// vpImageSimulator rendering the same scene in the same run.
#include "report/report.hpp"

namespace hibre::render {

void bench_render(hibre::bench::Report& report);

}  // namespace hibre::render
