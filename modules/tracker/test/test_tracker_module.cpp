// The tracker module on memq://, in one process: rendered frames (libs/render)
// go in on the camera channel as hibre.image_t, the features poster comes out
// and is compared with the projected truth; Track, Stop, loss and
// re-detection, bad frames.
#include <cmath>
#include <optional>
#include <vector>

#include <gtest/gtest.h>

#include <hibre/empty_t.hpp>
#include <hibre/features_t.hpp>
#include <hibre/image_t.hpp>
#include <hibre/module_status_t.hpp>
#include <hibre/set_parameter_t.hpp>
#include <hibre/track_t.hpp>

#include "frames.hpp"
#include "image_codec/image_codec.hpp"
#include "render/scene_builders.hpp"
#include "runtime/testing/rig.hpp"
#include "tracker/tracker_module.hpp"

namespace hibre::tracker {
namespace {

using Status = rt::Reply::Status;

struct Rig : rt::testing::Rig {
  Rig() : rt::testing::Rig(make_spec()) {}
  render::Scene scene = render::typical_room();
  rt::testing::Record<hibre::features_t> recorded = record_poster<hibre::features_t>("features");
  std::vector<hibre::features_t>& posters = *recorded;

  // One period of the module's task (20 ms), with messages pumped around it.
  void period() {
    pump();
    periods(1);
  }
  void send_image(const hibre::image_t& image) {
    feed("image", image);
    period();
  }
  // Renders the typical room from `pose`, sends it stamped `stamp_us`, runs a
  // period; returns the truth of that frame.
  test::TruthFrame send_frame(const Eigen::Isometry3d& pose, int64_t stamp_us) {
    test::TruthFrame f = test::render_frame(scene, pose);
    send_image(to_image(f.image, stamp_us));
    return f;
  }
  static hibre::image_t to_image(const render::Image8& img, int64_t stamp_us) {
    hibre::image_t m{};
    m.utime = stamp_us;
    m.width = img.width;
    m.height = img.height;
    m.size = img.width * img.height;
    m.data.assign(img.data.begin(), img.data.end());
    return m;
  }
  int64_t track(int16_t n_dots = 4, int32_t threshold = 0, double timeout_s = 0) {
    hibre::track_t t{};
    t.n_dots = n_dots;
    t.threshold = threshold;
    t.timeout_s = timeout_s;
    return client.send("tracker", "Track", t);
  }
};

// The typical room's plate is at (7.995, 3, 1): look at it from x metres away.
Eigen::Isometry3d looking_at_plate(double distance, double lateral = 0, double yaw = 0) {
  return render::camera_looking({7.995 - distance, 3.0 + lateral, 1.0}, yaw);
}

void expect_matches_truth(const hibre::features_t& f, const test::TruthFrame& truth) {
  ASSERT_EQ(f.n_points, 4);
  Eigen::Vector2d cog = Eigen::Vector2d::Zero();
  for (size_t k = 0; k < 4; ++k) {
    const auto& p = f.points[k];
    ASSERT_TRUE(truth.truth[k]);
    EXPECT_TRUE(p.valid) << "dot " << k << ": " << p.status;
    EXPECT_EQ(p.status, "ok");
    EXPECT_LT((Eigen::Vector2d(p.u, p.v) - *truth.truth[k]).norm(), 0.5) << "dot " << k;
    EXPECT_NEAR(p.x, (p.u - f.u0) / f.px, 1e-12);
    EXPECT_NEAR(p.y, (p.v - f.v0) / f.py, 1e-12);
    EXPECT_GT(p.quality, 0.5);
    EXPECT_LE(p.quality, 1.0);
    EXPECT_GT(p.pixel_count, 0);
    cog += *truth.truth[k] / 4;
  }
  EXPECT_TRUE(f.cog_valid);
  EXPECT_LT((Eigen::Vector2d(f.cog_u, f.cog_v) - cog).norm(), 0.5);
  EXPECT_NEAR(f.cog_x, (f.cog_u - f.u0) / f.px, 1e-12);
}

TEST(TrackerModule, IdleUntilTrackThenDoneAtTheFirstDetection) {
  Rig rig;
  rig.send_frame(looking_at_plate(3.0), 1000000);
  ASSERT_EQ(rig.posters.size(), 1u);
  EXPECT_EQ(rig.posters[0].state, "idle");
  EXPECT_EQ(rig.posters[0].n_points, 0);
  EXPECT_EQ(rig.posters[0].frame_utime, 1000000);

  const int64_t id = rig.track();
  EXPECT_EQ(rig.wait(id, false).status, Status::Accepted);
  rig.period();  // no new frame: nothing published, still detecting
  EXPECT_EQ(rig.posters.size(), 1u);
  EXPECT_EQ(rig.client.latest(id)->status, Status::Accepted);
  const test::TruthFrame truth = rig.send_frame(looking_at_plate(3.0), 1100000);
  ASSERT_EQ(rig.posters.size(), 2u);
  const hibre::features_t& f = rig.posters.back();
  EXPECT_EQ(f.state, "tracking");
  EXPECT_TRUE(f.valid);
  EXPECT_TRUE(f.detected_this_frame);
  EXPECT_EQ(f.frame_utime, 1100000);
  EXPECT_EQ(f.header.source, "tracker");
  EXPECT_EQ(f.frames, 1);
  EXPECT_EQ(f.detections, 1);
  expect_matches_truth(f, truth);
  rig.period();  // Track's step sees the detection
  const rt::Reply done = rig.wait(id);
  ASSERT_EQ(done.status, Status::Done);
  hibre::features_t out;
  ASSERT_TRUE(rt::decode(done.payload.data(), done.payload.size(), out));
  EXPECT_EQ(out.frame_utime, 1100000);
  EXPECT_TRUE(out.detected_this_frame);
}

TEST(TrackerModule, FollowsAnApproachWithinHalfAPixelOfTheTruth) {
  Rig rig;
  rig.track();
  for (int i = 0; i < 30; ++i) {  // 10 frames/s, 3 s: from 4 m to 1.6 m, drifting sideways
    const double s = i / 29.0;
    const test::TruthFrame truth =
        rig.send_frame(looking_at_plate(4.0 - 2.4 * s, 0.3 * s, 0.05 * std::sin(3 * s)), 100000 * (i + 1));
    ASSERT_EQ(rig.posters.size(), static_cast<size_t>(i + 1));
    const hibre::features_t& f = rig.posters.back();
    ASSERT_EQ(f.state, "tracking") << "frame " << i << ": " << f.reason;
    EXPECT_EQ(f.detected_this_frame, i == 0);
    expect_matches_truth(f, truth);
  }
  EXPECT_EQ(rig.posters.back().detections, 1);
  EXPECT_EQ(rig.posters.back().losses, 0);
  EXPECT_EQ(rig.posters.back().frames, 30);
}

TEST(TrackerModule, ReportsALossAndRedetectsWhenTheTargetComesBack) {
  Rig rig;
  rig.track();
  int64_t stamp = 0;
  auto frame_at_yaw = [&](double yaw) {
    stamp += 100000;
    return rig.send_frame(looking_at_plate(2.5, 0, yaw), stamp);
  };
  // Turn away until the target leaves the image, then back.
  std::vector<double> yaws;
  for (int i = 0; i <= 12; ++i) yaws.push_back(0.05 * i);
  for (int i = 11; i >= 0; --i) yaws.push_back(0.05 * i);
  int lost_at = -1, back_at = -1;
  for (size_t i = 0; i < yaws.size(); ++i) {
    const test::TruthFrame truth = frame_at_yaw(yaws[i]);
    const hibre::features_t& f = rig.posters.back();
    if (f.lost_this_frame && lost_at < 0) {
      lost_at = static_cast<int>(i);
      EXPECT_EQ(f.state, "lost");
      EXPECT_FALSE(f.valid);
      EXPECT_FALSE(f.reason.empty());
      EXPECT_EQ(f.losses, 1);
    }
    if (lost_at >= 0 && back_at < 0 && f.detected_this_frame) {
      back_at = static_cast<int>(i);
      EXPECT_EQ(f.state, "tracking");
      EXPECT_EQ(f.detections, 2);
      expect_matches_truth(f, truth);
    }
    if (f.valid) expect_matches_truth(f, truth);
  }
  ASSERT_GE(lost_at, 1);
  ASSERT_GT(back_at, lost_at);
  EXPECT_EQ(rig.posters.back().state, "tracking");
  EXPECT_EQ(rig.posters.back().losses, 1);
}

TEST(TrackerModule, BadFramesAreCountedAndRefusedWithoutHarm) {
  Rig rig;
  rig.track();
  rig.send_frame(looking_at_plate(3.0), 100000);
  ASSERT_EQ(rig.posters.size(), 1u);
  const test::TruthFrame good = test::render_frame(rig.scene, looking_at_plate(3.0));

  hibre::image_t wrong_size = Rig::to_image(good.image, 200000);
  wrong_size.size -= 10;  // says fewer bytes than width * height
  wrong_size.data.resize(static_cast<size_t>(wrong_size.size));
  rig.send_image(wrong_size);
  hibre::image_t small{};  // consistent, but not the camera's 640x480
  small.utime = 300000;
  small.width = 320;
  small.height = 240;
  small.size = 320 * 240;
  small.data.assign(320 * 240, 200);
  rig.send_image(small);
  hibre::image_t empty{};
  empty.utime = 350000;
  rig.send_image(empty);
  rig.send_image(Rig::to_image(good.image, 100000));  // its stamp does not increase
  EXPECT_EQ(rig.posters.size(), 1u);  // nothing published for them

  // Bytes that are no image_t at all: the runtime counts them as undecodable.
  std::vector<uint8_t> bytes = rt::encode(Rig::to_image(good.image, 400000));
  bytes.resize(bytes.size() / 2);
  rig.bus.publish(kDefaultCameraChannel, bytes.data(), bytes.size());
  rig.period();
  EXPECT_EQ(rig.module.status().undecodable, 1);

  rig.send_frame(looking_at_plate(3.0), 500000);
  ASSERT_EQ(rig.posters.size(), 2u);
  const hibre::features_t& f = rig.posters.back();
  EXPECT_EQ(f.bad_frames, 4);
  EXPECT_EQ(f.state, "tracking");
  expect_matches_truth(f, good);
}

// The same frames as PNG (image_t.format "png", as the simulator publishes
// them) give the same posters as raw; a PNG that is damaged, cut short or of
// another size is refused and counted, and the next good frame is tracked.
TEST(TrackerModule, PngFramesTrackAsRawAndBadOnesAreRefused) {
  const auto as_png = [](const render::Image8& img, int64_t stamp_us) {
    hibre::image_t m = Rig::to_image(img, stamp_us);
    m.format = image_codec::kPng;
    m.data = image_codec::encode_png(img.data.data(), img.width, img.height);
    m.size = static_cast<int32_t>(m.data.size());
    return m;
  };
  Rig raw, png;
  raw.track();
  png.track();
  for (int i = 0; i < 3; ++i) {
    const test::TruthFrame f = test::render_frame(raw.scene, looking_at_plate(3.0 - 0.2 * i));
    raw.send_image(Rig::to_image(f.image, 100000 * (i + 1)));
    png.send_image(as_png(f.image, 100000 * (i + 1)));
  }
  ASSERT_EQ(png.posters.size(), 3u);
  for (size_t i = 0; i < 3; ++i) EXPECT_EQ(rt::encode(png.posters[i]), rt::encode(raw.posters[i]));

  const test::TruthFrame good = test::render_frame(png.scene, looking_at_plate(2.4));
  hibre::image_t cut = as_png(good.image, 400000);
  cut.data.resize(cut.data.size() / 2);
  cut.size = static_cast<int32_t>(cut.data.size());
  png.send_image(cut);
  hibre::image_t flipped = as_png(good.image, 410000);
  flipped.data[flipped.data.size() / 2] ^= 0xff;
  png.send_image(flipped);
  hibre::image_t other = as_png(good.image, 420000);
  other.width = 320;  // not the camera's size
  png.send_image(other);
  hibre::image_t unknown = Rig::to_image(good.image, 430000);
  unknown.format = "jpeg";
  png.send_image(unknown);
  EXPECT_EQ(png.posters.size(), 3u);
  png.send_image(as_png(good.image, 500000));
  ASSERT_EQ(png.posters.size(), 4u);
  EXPECT_EQ(png.posters.back().bad_frames, 4);
  expect_matches_truth(png.posters.back(), good);
}

TEST(TrackerModule, TrackRefusesBadTargetsAndTimesOutWithoutOne) {
  Rig rig;
  EXPECT_EQ(rig.wait(rig.track(3)).exception, rt::exc::kInvalidArgument);
  EXPECT_EQ(rig.wait(rig.track(4, 300)).exception, rt::exc::kInvalidArgument);
  EXPECT_EQ(rig.wait(rig.track(4, 0, -1)).exception, rt::exc::kInvalidArgument);
  const int64_t id = rig.track(4, 0, 0.3);
  rig.wait(id, false);
  for (int i = 0; i < 20; ++i) {  // looking away from the target
    rig.send_frame(render::camera_looking({4, 3, 1}, M_PI), 100000 * (i + 1));
    if (rig.client.latest(id)->final()) break;
  }
  const rt::Reply r = rig.wait(id);
  EXPECT_EQ(r.status, Status::Error);
  EXPECT_EQ(r.exception, kNotDetected);
  EXPECT_EQ(rig.posters.back().state, "detecting");
}

TEST(TrackerModule, StopReturnsToIdleAndInterruptsTrack) {
  Rig rig;
  const int64_t track = rig.track();
  rig.wait(track, false);
  const int64_t stop = rig.client.send("tracker", "Stop", hibre::empty_t{});
  EXPECT_EQ(rig.wait(track).status, Status::Interrupted);
  rig.period();
  EXPECT_EQ(rig.wait(stop).status, Status::Done);
  rig.send_frame(looking_at_plate(3.0), 100000);
  EXPECT_EQ(rig.posters.back().state, "idle");
}

TEST(TrackerModule, NormalizesWithItsIntrinsicParameters) {
  Rig rig;
  hibre::set_parameter_t p{};
  p.name = "px";
  p.value_json = "500";
  EXPECT_EQ(rig.wait(rig.client.send("tracker", "SetParameter", p)).status, Status::Done);
  p.name = "u0";
  p.value_json = "300";
  EXPECT_EQ(rig.wait(rig.client.send("tracker", "SetParameter", p)).status, Status::Done);
  rig.track();
  rig.send_frame(looking_at_plate(3.0), 100000);
  const hibre::features_t& f = rig.posters.back();
  ASSERT_EQ(f.state, "tracking");
  EXPECT_EQ(f.px, 500);
  EXPECT_EQ(f.u0, 300);
  for (const auto& q : f.points) EXPECT_NEAR(q.x, (q.u - 300) / 500, 1e-12);
}

}  // namespace
}  // namespace hibre::tracker
