#pragma once
// The lines module ("lines", executable hibre-lines): the wall/floor boundary
// tracker (line_tracker.hpp) as a GenoM-style module. Its declaration is
// make_spec() in lines_module.cpp:
//
//   input     image   hibre.image_t  HIBRE_HW/camera (8-bit gray frames)
//   poster    line    hibre.line_t   HIBRE/lines/line, once per frame processed
//   services  TrackLine (activity, hibre.track_line_t -> hibre.line_t): find the
//               boundary of a wall on the asked side; DONE at its first detection
//               (tracking goes on until Stop or the next TrackLine); not_detected
//               after timeout_s, bad_request on a bad side
//             Stop (activity, empty): back to idle; interrupts TrackLine
//   params    px, py, u0, v0 (as hibre-sim's camera), min_contrast, image_width,
//             image_height, me_range, me_threshold
//   period    20 ms (each new frame is processed at the first period after it)
//
// Frames, raw or PNG, are read as the tracker reads them
// (shared::read_camera_frame); a refused frame is counted in line_t.bad_frames and never stops
// the module.
#include <cstdint>

#include <hibre/line_t.hpp>

#include "lines/config.hpp"
#include "lines/output.hpp"
#include "runtime/spec.hpp"

namespace hibre::lines {

inline const char* const kNotDetected = "not_detected";  // TrackLine: nothing within its timeout
inline const char* const kBadRequest = "bad_request";    // TrackLine: a side other than left or right

rt::ModuleSpec make_spec();

// The line poster's content for one frame; counters are left to the caller.
hibre::line_t to_message(const LineOutput& out, Side side, const Intrinsics& camera, int64_t frame_utime);

}  // namespace hibre::lines
