#pragma once
// The wall/floor boundary tracker: detects the boundary of the configured
// side (detector.hpp), then tracks it frame to frame with ViSP's moving edges
// (vpMe, vpMeLine), measuring each frame's line by a sub-pixel fit to the
// edge along the moving edges' line and its extent by probes along it
// (boundary.hpp). A frame where it cannot be measured is a loss (with its
// reason); then the whole frame is searched, that same frame first (a fast
// pan may outrun the moving edges), then every frame until it is found.
#include <memory>
#include <vector>

#include "lines/config.hpp"
#include "lines/output.hpp"
#include "image_codec/gray_view.hpp"

class vpMe;
class vpMeLine;

namespace hibre::lines {

class LineTracker {
 public:
  // Throws std::invalid_argument when validate(config) finds a problem.
  explicit LineTracker(const LineConfig& config);
  ~LineTracker();
  LineTracker(const LineTracker&) = delete;
  LineTracker& operator=(const LineTracker&) = delete;

  // One frame. Throws std::invalid_argument (and changes nothing) on a frame
  // GrayView::validate refuses or a stamp that does not increase.
  LineOutput process(const image_codec::GrayView& frame, double stamp_s);

  // Back to detecting (the counters are the caller's).
  void reset();
  LineState state() const { return state_; }
  // Whole-frame searches run since construction (the tests and the bench read it).
  int searches() const { return searches_; }
  const LineConfig& config() const { return config_; }

 private:
  // A tracking frame: "" with `out` filled, or why the line is lost.
  std::string track(const image_codec::GrayView& frame, LineOutput& out);
  // A search of the whole frame (detecting or lost); tracking when found.
  LineOutput detect(const image_codec::GrayView& frame);
  LineOutput search(const image_codec::GrayView& frame);
  bool start_moving_edges(const image_codec::GrayView& frame, const Eigen::Vector2d& far, const Eigen::Vector2d& near);
  // Measures the boundary near `line` (from the detector or the moving
  // edges); "" on success, else why not.
  std::string measure(const image_codec::GrayView& frame, const PixelLine& line, const Eigen::Vector2d& seed,
                      double seed_range, LineOutput& out);

  LineConfig config_;
  LineState state_ = LineState::detecting;
  std::unique_ptr<vpMe> me_;
  std::unique_ptr<vpMeLine> me_line_;
  double sign_ = 1;      // +1: the wall is brighter than the floor
  double contrast_ = 0;  // at detection
  double floor_gray_ = 0;
  double last_stamp_ = 0;
  bool have_stamp_ = false;
  // The pixels of the last frame whose search found nothing (empty: none).
  // A search is a function of the frame and the config alone, so the same
  // pixels again (a robot standing still) are answered without searching.
  std::vector<uint8_t> not_found_;
  int not_found_width_ = 0;
  int searches_ = 0;
};

}  // namespace hibre::lines
