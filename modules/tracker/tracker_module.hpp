#pragma once
// The tracker module ("tracker", executable hibre-tracker): wraps the 4-dot
// target tracker core (tracker.hpp) as a GenoM-style module. Its declaration
// is make_spec() in tracker_module.cpp:
//
//   input     image     hibre.image_t     HIBRE_HW/camera (8-bit gray frames, raw or PNG)
//   poster    features  hibre.features_t  HIBRE/tracker/features, once per frame processed
//   services  Track (activity, hibre.track_t -> hibre.features_t): start tracking the
//               target; DONE at its first detection (tracking goes on), not_detected
//               after track_t.timeout_s
//             Stop (activity, empty): stop tracking (back to idle); interrupts Track
//   params    px, py, u0, v0 (intrinsics, as hibre-sim's defaults), threshold,
//             min_dot_pixels, image_width, image_height
//   period    20 ms (each new frame is processed at the first period after it)
//
// A loss is reported in the poster (state lost, lost_this_frame, reason) and
// counted; the tracker then searches the whole frame until the target comes
// back. A frame that is inconsistent (size != width * height), of the wrong
// dimensions, or whose stamp does not increase is refused and counted in
// features_t.bad_frames; it never stops the module.
#include <cstdint>
#include <string>

#include <hibre/features_t.hpp>
#include <hibre/image_t.hpp>

#include "tracker/config.hpp"
#include "tracker/output.hpp"
#include "runtime/spec.hpp"
#include "shared/camera_frame.hpp"

namespace hibre::tracker {

inline const char* const kDefaultCameraChannel = shared::kCameraChannel;
inline const char* const kNotDetected = "not_detected";  // Track: no detection within its timeout

rt::ModuleSpec make_spec();

// The features poster's content for one frame (the module's encoding of a
// TrackerOutput). Counters are left to the caller.
hibre::features_t to_message(const TrackerOutput& out, const CameraIntrinsics& camera,
                             int64_t frame_utime);

}  // namespace hibre::tracker
