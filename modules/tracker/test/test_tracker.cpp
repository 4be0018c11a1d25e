// The tracker on rendered frames along camera trajectories, against the
// projected truth: tracking, loss (target leaves the image, occlusion, two
// dots merging) and re-detection.
#include <functional>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "frames.hpp"
#include "render/scene_builders.hpp"
#include "tracker/tracker.hpp"

namespace hibre::tracker {
namespace {

constexpr double kDt = 0.04;  // 25 frames/s

struct Trajectory {
  std::vector<TrackerOutput> out;
  std::vector<test::TruthFrame> frames;
};

Trajectory run(const render::Scene& s, int n, const std::function<Eigen::Isometry3d(double)>& pose,
        const render::RenderOptions& options = {}) {
  TargetTracker tracker(test::default_config());
  Trajectory r;
  for (int i = 0; i < n; ++i) {
    const double t = i * kDt;
    render::RenderOptions o = options;
    o.noise_seed = static_cast<uint64_t>(i);
    r.frames.push_back(test::render_frame(s, pose(t), o));
    r.out.push_back(tracker.process(test::view(r.frames.back().image), t));
  }
  return r;
}

// Whatever happens, a point reported valid is within 0.5 px of the truth.
void expect_valid_points_accurate(const Trajectory& r) {
  for (size_t i = 0; i < r.out.size(); ++i) {
    for (size_t k = 0; k < 4; ++k) {
      const TrackedPoint& p = r.out[i].points[k];
      if (!p.valid) continue;
      ASSERT_TRUE(r.frames[i].truth[k]);
      EXPECT_LT((p.pixel - *r.frames[i].truth[k]).norm(), 0.5) << "frame " << i << " dot " << k;
    }
  }
}

Eigen::Isometry3d approach(double t) {  // 4 s: from 5 m to 1.5 m, panning
  const double s = t / 4.0;
  return render::camera_looking({3.0 + 3.5 * s, 2.7 + 0.5 * s, 0.9 + 0.2 * s},
                                0.15 * std::sin(2 * M_PI * t / 3), 0.03 * std::sin(2 * M_PI * t / 2));
}

TEST(Tracker, FollowsTheTargetAlongAnApproach) {
  const render::Scene s = render::typical_room();
  const Trajectory r = run(s, 100, approach);
  const render::Intrinsics k;
  for (size_t i = 0; i < r.out.size(); ++i) {
    const TrackerOutput& o = r.out[i];
    ASSERT_EQ(o.state, TrackerState::tracking) << "frame " << i << " " << o.reason;
    EXPECT_EQ(o.detections, 1u);
    EXPECT_TRUE(o.cog_valid);
    EXPECT_EQ(o.detected_this_frame, i == 0);
    Eigen::Vector2d cog = Eigen::Vector2d::Zero();
    for (size_t d = 0; d < 4; ++d) {
      const TrackedPoint& p = o.points[d];
      const Eigen::Vector2d t = *r.frames[i].truth[d];
      cog += t / 4;
      EXPECT_TRUE(p.valid);
      EXPECT_LT((p.pixel - t).norm(), 0.5) << "frame " << i << " dot " << d;
      EXPECT_NEAR(p.normalized.x(), (p.pixel.x() - k.u0) / k.px, 1e-12);
      EXPECT_NEAR(p.normalized.y(), (p.pixel.y() - k.v0) / k.py, 1e-12);
      EXPECT_GT(p.quality, 0.5);
      if (i > 0) {  // the truth lies in the predicted window
        EXPECT_TRUE(t.x() >= p.window.u_min && t.x() <= p.window.u_max && t.y() >= p.window.v_min &&
                    t.y() <= p.window.v_max);
      }
    }
    EXPECT_LT((o.cog_pixel - cog).norm(), 0.5);
  }
  // The window shrinks once the filter knows the velocity.
  EXPECT_LT(r.out[20].points[0].window.width(), r.out[1].points[0].window.width());
}

TEST(Tracker, FollowsThroughNoiseAndBlur) {
  const render::Scene s = render::typical_room();
  render::RenderOptions o;
  o.noise_sigma = 5;
  o.blur_sigma = 0.7;
  const Trajectory r = run(s, 60, approach, o);
  for (const TrackerOutput& out : r.out) EXPECT_EQ(out.state, TrackerState::tracking) << out.reason;
  expect_valid_points_accurate(r);
}

TEST(Tracker, LosesTheTargetLeavingTheImageAndRedetectsIt) {
  const render::Scene s = render::typical_room();
  // Pan away to 0.9 rad and back over 4 s: the target leaves on the left.
  const auto pan = [](double t) {
    return render::camera_looking({4.5, 3.1, 1.0}, 0.9 * std::pow(std::sin(M_PI * t / 4), 2));
  };
  const Trajectory r = run(s, 100, pan);
  expect_valid_points_accurate(r);
  int lost_events = 0, lost_frames = 0, redetections = 0;
  for (size_t i = 1; i < r.out.size(); ++i) {
    const TrackerOutput& o = r.out[i];
    if (o.lost_this_frame) {
      ++lost_events;
      EXPECT_FALSE(o.reason.empty());
      EXPECT_FALSE(o.cog_valid);
      const bool why = std::any_of(o.points.begin(), o.points.end(),
                                   [](const TrackedPoint& p) { return p.status == PointStatus::out_of_image; });
      EXPECT_TRUE(why) << o.reason;
    }
    if (o.state == TrackerState::lost) {
      ++lost_frames;
      if (!o.lost_this_frame) {
        for (const TrackedPoint& p : o.points) EXPECT_FALSE(p.valid);
      }
    }
    if (o.detected_this_frame) ++redetections;
  }
  EXPECT_EQ(lost_events, 1);
  EXPECT_GT(lost_frames, 10);
  EXPECT_EQ(redetections, 1);
  EXPECT_EQ(r.out.back().state, TrackerState::tracking);
  EXPECT_EQ(r.out.back().detections, 2u);
  // Identity after re-detection: point k is dot k again.
  for (size_t k = 0; k < 4; ++k) EXPECT_TRUE(r.out.back().points[k].valid);
}

// A small, far target swept out of the image faster than its dot spacing per
// frame (the fig02 mission: the camera turning at ~1 rad/s at 10 frames/s):
// tracked while inside, then lost as out_of_image, not as a merge of
// neighbours (dots predicted past the edge give back the blob they took).
TEST(Tracker, ReportsAFastExitAsOutOfImage) {
  const render::Scene s = render::typical_room();
  // 6 m from the plate the dots are 20 px apart; the yaw (to the left)
  // accelerates up to 0.06 rad (36 px) per frame: the target leaves on the
  // right. Several starting angles, so that the exit falls at every phase of
  // the frame grid.
  for (int phase = 0; phase < 24; ++phase) {
    SCOPED_TRACE("phase " + std::to_string(phase));
    const double yaw0 = 0.2 + 0.0025 * phase;
    const Trajectory r = run(s, 14, [yaw0](double t) {
      const double k = t / kDt;
      return render::camera_looking({7.995 - 6.0, 3.0, 1.0}, yaw0 + 0.003 * k * k);
    });
    expect_valid_points_accurate(r);
    int lost_at = -1;
    for (size_t i = 0; i < r.out.size() && lost_at < 0; ++i) {
      if (r.out[i].lost_this_frame) lost_at = static_cast<int>(i);
    }
    ASSERT_GT(lost_at, 2);
    const TrackerOutput& o = r.out[static_cast<size_t>(lost_at)];
    for (size_t i = 0; i < static_cast<size_t>(lost_at); ++i)
      EXPECT_EQ(r.out[i].state, TrackerState::tracking) << "frame " << i << ": " << r.out[i].reason;
    EXPECT_NE(o.reason.find("out_of_image"), std::string::npos) << o.reason;
    for (const TrackedPoint& p : o.points) EXPECT_NE(p.status, PointStatus::merged);
    // Lost when a dot truly reached the edge (within a dot's size of it, or
    // beyond), and not before.
    auto max_u = [&r](int frame) {
      double m = -1e9;
      for (const auto& t : r.frames[static_cast<size_t>(frame)].truth) m = std::max(m, t ? t->x() : 1e9);
      return m;
    };
    EXPECT_GT(max_u(lost_at), 639 - 4.0);
    EXPECT_LT(max_u(lost_at - 1), 639 - 2.0);
  }
}

// The fig02 mission's exit, frame by frame (camera headings of its run, 10
// frames/s): the target 6.2 m away with 0.025 m dots 19 px apart, turning
// out through the right edge. The dots predicted past the edge find their
// neighbours' blobs in their (still large) windows: that is an exit, not a
// merge, and the dots still inside keep their own blobs.
TEST(Tracker, ReportsTheExitOfASmallFarTargetAsOutOfImage) {
  render::Scene s = render::typical_room();
  s.cylinders.clear();  // one stands in the line of sight
  for (auto& dot : s.plates.at(0).dots) dot.radius = 0.025;
  const double headings[] = {0.0, 0.033, 0.109, 0.166, 0.213};
  TargetTracker tracker(test::default_config());
  TrackerOutput o;
  size_t i = 0;
  for (; i < 5; ++i) {
    const test::TruthFrame f = test::render_frame(s, render::camera_looking({7.995 - 6.19, 4.8, 1.0}, headings[i]));
    o = tracker.process(test::view(f.image), 0.1 * static_cast<double>(i));
    if (o.lost_this_frame) break;
    ASSERT_EQ(o.state, TrackerState::tracking) << "frame " << i << ": " << o.reason;
    for (size_t k = 0; k < 4; ++k) EXPECT_LT((o.points[k].pixel - *f.truth[k]).norm(), 0.5) << i << " " << k;
  }
  ASSERT_EQ(i, 4u);  // lost in the last frame, when the right dots are past the edge
  EXPECT_NE(o.reason.find("out_of_image"), std::string::npos) << o.reason;
  for (const TrackedPoint& p : o.points) EXPECT_NE(p.status, PointStatus::merged);
}

TEST(Tracker, LosesTheTargetBehindACylinderAndRedetectsIt) {
  render::Scene s = render::typical_room();
  s.cylinders.clear();
  render::Cylinder c;
  c.centre = {6.0, 3.0};
  c.radius = 0.1;
  c.height = 2.0;
  s.cylinders.push_back(c);
  // Sideways along y: the cylinder sweeps across the plate.
  const auto slide = [](double t) { return render::camera_looking({4.0, 2.3 + 1.4 * t / 4, 1.0}, 0.0); };
  const Trajectory r = run(s, 100, slide);
  expect_valid_points_accurate(r);
  int lost_events = 0;
  for (const TrackerOutput& o : r.out) {
    if (!o.lost_this_frame) continue;
    ++lost_events;
    EXPECT_FALSE(o.reason.empty());
  }
  EXPECT_GE(lost_events, 1);
  EXPECT_EQ(r.out.back().state, TrackerState::tracking);
  EXPECT_GE(r.out.back().detections, 2u);
}

// Synthetic frames: a plate with 4 anti-aliased disks, dot 1 sliding onto dot 0.
render::Image8 synthetic(double gap) {
  render::Image8 img(640, 480, 60);
  cv::Mat m(480, 640, CV_8UC1, img.data.data());
  cv::rectangle(m, cv::Rect(150, 100, 340, 280), cv::Scalar(240), cv::FILLED);
  constexpr int kShift = 4, kScale = 1 << kShift;
  auto disk = [&](double u, double v) {
    cv::circle(m, cv::Point(static_cast<int>(u * kScale), static_cast<int>(v * kScale)), 10 * kScale,
               cv::Scalar(20), cv::FILLED, cv::LINE_AA, kShift);
  };
  disk(220, 160);
  disk(220 + 20 + gap, 160);  // top-right, gap pixels between the disks' edges
  disk(420, 320);
  disk(220, 320);
  return img;
}

TEST(Tracker, ReportsTwoDotsMerging) {
  TargetTracker tracker(test::default_config());
  double t = 0;
  render::Image8 img = synthetic(180);
  TrackerOutput o = tracker.process(test::view(img), t);
  ASSERT_EQ(o.state, TrackerState::tracking);
  bool merged = false;
  for (double gap = 180; gap > -6 && !merged; gap -= 6) {
    img = synthetic(gap);
    o = tracker.process(test::view(img), t += kDt);
    if (o.lost_this_frame) {
      merged = o.points[0].status == PointStatus::merged && o.points[1].status == PointStatus::merged;
      EXPECT_TRUE(merged) << "lost at gap " << gap << ": " << o.reason;
      EXPECT_LT(gap, 2);  // not before the disks touch
      break;
    }
    EXPECT_EQ(o.state, TrackerState::tracking) << "gap " << gap;
  }
  EXPECT_TRUE(merged);
}

// Right after a detection the Kalman velocity is zero, so a target moving by
// more than half its dot spacing per frame puts each dot's prediction nearer
// a neighbour's blob: the one-to-one assignment keeps every dot on its own.
TEST(Tracker, KeepsEachDotOnItsOwnBlobWhenTheFirstMoveExceedsHalfTheSpacing) {
  const render::Scene s = render::typical_room();
  // 2.5 m from the plate the dots are 48 px apart; turning 0.06 rad a frame
  // moves them 36 px.
  const Trajectory r = run(s, 8, [](double t) {
    return render::camera_looking({7.995 - 2.5, 3.0, 1.0}, 0.06 * t / kDt);
  });
  for (size_t i = 0; i < r.out.size(); ++i) {
    ASSERT_EQ(r.out[i].state, TrackerState::tracking) << "frame " << i << ": " << r.out[i].reason;
    EXPECT_EQ(r.out[i].detections, 1u);
  }
  expect_valid_points_accurate(r);
  const double first_move = (*r.frames[1].truth[0] - *r.frames[0].truth[0]).norm();
  const double spacing = (*r.frames[0].truth[1] - *r.frames[0].truth[0]).norm();
  EXPECT_GT(first_move, 0.6 * spacing);
}

}  // namespace
}  // namespace hibre::tracker
