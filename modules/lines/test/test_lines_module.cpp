// The lines module on memq://, in one process: rendered frames go in on the
// camera channel as hibre.image_t, the line poster comes out and is compared
// with the projected boundary; TrackLine, Stop, the typed exceptions, loss
// and re-detection, bad frames.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include <hibre/empty_t.hpp>
#include <hibre/image_t.hpp>
#include <hibre/line_t.hpp>
#include <hibre/module_status_t.hpp>
#include <hibre/track_line_t.hpp>

#include "frames.hpp"
#include "lines/lines_module.hpp"
#include "runtime/testing/rig.hpp"

namespace hibre::lines {
namespace {

using Status = rt::Reply::Status;

struct Rig : rt::testing::Rig {
  Rig() : rt::testing::Rig(make_spec()) {}
  render::Scene scene = test::wall_scene({-5, 1}, {7, 1});  // a left wall that ends 7 m ahead
  rt::testing::Record<hibre::line_t> recorded = record_poster<hibre::line_t>("line");
  std::vector<hibre::line_t>& posters = *recorded;

  void period() {
    pump();
    periods(1);
  }
  void send_image(const hibre::image_t& image) {
    feed("image", image);
    period();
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
  test::WallFrame send_frame(double x, double yaw, int64_t stamp_us) {
    test::WallFrame f = test::render_wall(scene, test::camera_at(x, 0, yaw));
    send_image(to_image(f.image, stamp_us));
    return f;
  }
  int64_t track(const std::string& side, double timeout_s = 0) {
    hibre::track_line_t t{};
    t.side = side;
    t.timeout_s = timeout_s;
    return client.send("lines", "TrackLine", t);
  }
};

TEST(LinesModule, IdleThenTrackLineDoneAtTheFirstDetection) {
  Rig rig;
  rig.send_frame(0, 0.35, 1000000);
  ASSERT_EQ(rig.posters.size(), 1u);
  EXPECT_EQ(rig.posters[0].state, "idle");
  EXPECT_FALSE(rig.posters[0].valid);

  const int64_t id = rig.track("left");
  EXPECT_EQ(rig.wait(id, false).status, Status::Accepted);
  const test::WallFrame f = rig.send_frame(0.05, 0.35, 1040000);
  ASSERT_EQ(rig.posters.size(), 2u);
  const hibre::line_t& m = rig.posters.back();
  EXPECT_EQ(m.state, "tracking");
  EXPECT_TRUE(m.valid);
  EXPECT_TRUE(m.detected_this_frame);
  EXPECT_EQ(m.side, "left");
  EXPECT_EQ(m.frame_utime, 1040000);
  EXPECT_NEAR(m.theta, f.truth.theta, 0.002);
  EXPECT_NEAR(test::pixel_distance_at_row({m.rho, m.theta}, f.truth, 400, Intrinsics{}), 0, 0.3);
  EXPECT_LT(m.v1, m.v2);  // 1 is the far end
  ASSERT_TRUE(m.end_visible);
  EXPECT_LT(std::hypot(m.end_u - f.end_px->x(), m.end_v - f.end_px->y()), 3.0);
  EXPECT_EQ(m.px, 600);
  rig.period();
  const rt::Reply done = rig.wait(id);
  ASSERT_EQ(done.status, Status::Done);
  const hibre::line_t out = rig.output<hibre::line_t>(done);
  EXPECT_EQ(out.frame_utime, 1040000);
  EXPECT_TRUE(out.detected_this_frame);

  // Tracking goes on after DONE.
  for (int i = 2; i < 20; ++i) rig.send_frame(0.05 * i, 0.35, 1000000 + 40000 * i);
  EXPECT_EQ(rig.posters.back().state, "tracking");
  EXPECT_EQ(rig.posters.back().detections, 1);
  EXPECT_EQ(rig.posters.back().frames, 19);

  // Stop: idle again.
  const int64_t stop = rig.send("Stop", hibre::empty_t{});
  rig.period();  // an activity: it runs on the task
  EXPECT_EQ(rig.wait(stop).status, Status::Done);
  rig.send_frame(1.0, 0.35, 3000000);
  EXPECT_EQ(rig.posters.back().state, "idle");
}

TEST(LinesModule, TypedExceptions) {
  Rig rig;
  const rt::Reply bad = rig.wait(rig.track("up"));
  EXPECT_EQ(bad.status, Status::Error);
  EXPECT_EQ(bad.exception, kBadRequest);
  EXPECT_NE(bad.message.find("up"), std::string::npos);
  EXPECT_EQ(rig.wait(rig.track("left", -1)).exception, kBadRequest);
  // The right side of a left wall is never found: not_detected at the timeout.
  const int64_t id = rig.track("right", 0.2);
  for (int i = 0; i < 15; ++i) rig.send_frame(0.0, 0.35, 100000 + 20000 * i);
  const rt::Reply r = rig.wait(id);
  EXPECT_EQ(r.status, Status::Error);
  EXPECT_EQ(r.exception, kNotDetected);
  EXPECT_EQ(rig.posters.back().state, "detecting");
}

TEST(LinesModule, LossAndRedetection) {
  Rig rig;
  rig.scene = test::wall_scene({-5, 1}, {1000, 1});
  rig.track("left");
  int64_t t = 0;
  for (double yaw = 0.35; yaw > -0.6; yaw -= 0.03) rig.send_frame(0, yaw, t += 40000);
  EXPECT_EQ(rig.posters.back().state, "lost");
  EXPECT_EQ(rig.posters.back().losses, 1);
  for (double yaw = -0.6; yaw < 0.35; yaw += 0.03) rig.send_frame(0, yaw, t += 40000);
  EXPECT_EQ(rig.posters.back().state, "tracking");
  EXPECT_EQ(rig.posters.back().detections, 2);
}

TEST(LinesModule, BadFramesAreRefusedAndCounted) {
  Rig rig;
  rig.track("left");
  const test::WallFrame good = rig.send_frame(0, 0.35, 100000);
  ASSERT_EQ(rig.posters.size(), 1u);
  hibre::image_t wrong_size = Rig::to_image(good.image, 200000);
  wrong_size.size = 5;
  rig.send_image(wrong_size);
  hibre::image_t small = Rig::to_image(good.image, 300000);
  small.width = 320;
  small.size = 320 * 480;
  small.data.resize(320 * 480);
  rig.send_image(small);
  hibre::image_t empty{};
  empty.utime = 400000;
  rig.send_image(empty);
  rig.send_image(Rig::to_image(good.image, 100000));  // its stamp does not increase
  EXPECT_EQ(rig.posters.size(), 1u);
  const std::vector<uint8_t> bytes = {1, 2, 3};
  rig.bus.publish(rig.channel_of("image"), bytes.data(), bytes.size());
  rig.period();
  EXPECT_EQ(rig.module.status().undecodable, 1);
  rig.send_frame(0.05, 0.35, 500000);
  ASSERT_EQ(rig.posters.size(), 2u);
  EXPECT_EQ(rig.posters.back().bad_frames, 4);
  EXPECT_TRUE(rig.posters.back().valid);
}

}  // namespace
}  // namespace hibre::lines
