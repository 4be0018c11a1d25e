// The sick module through the runtime on memq://: scans from sweeps, invalid
// readings and refused sweeps, malformed messages, Start/Stop, SetRate.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <hibre/empty_t.hpp>
#include <hibre/hw_laser_t.hpp>
#include <hibre/rate_t.hpp>
#include <hibre/scan_t.hpp>
#include <hibre/set_parameter_t.hpp>
#include <hibre/text_t.hpp>

#include "sick/sick_module.hpp"
#include "runtime/testing/rig.hpp"

namespace hibre::sick {
namespace {

using S = rt::Reply::Status;
using Empty = hibre::empty_t;

struct SickRig : rt::testing::Rig {
  SickRig() : Rig(make_spec()) {}
  rt::testing::Record<hibre::scan_t> recorded = record_poster<hibre::scan_t>("scan");
  std::vector<hibre::scan_t>& scans = *recorded;

  static hibre::hw_laser_t sweep(float range = 2.0f, int beams = 361) {
    hibre::hw_laser_t l{};
    l.angle_min = static_cast<float>(-M_PI / 2);
    l.angle_increment = static_cast<float>(M_PI / (beams - 1));
    l.range_max = 8.0f;
    l.n = static_cast<int16_t>(beams);
    l.ranges.assign(static_cast<size_t>(beams), range);
    return l;
  }
  void send(hibre::hw_laser_t l) {
    l.utime = utime;
    feed("laser", l);
  }
  // A sweep before each period, as a 40 Hz laser gives.
  void periods_with_sweeps(int n) {
    for (int i = 0; i < n; ++i) {
      send(sweep(1.0f + 0.01f * static_cast<float>(i)));
      periods(1);
    }
  }
  nlohmann::json statistics() {
    return nlohmann::json::parse(output<hibre::text_t>(call("Statistics", Empty{})).text);
  }
};

TEST(SickModule, PublishesAScanForEachNewSweep) {
  SickRig rig;
  rig.periods(3);
  EXPECT_TRUE(rig.scans.empty());  // no sweep, no scan
  auto l = SickRig::sweep(2.5f);
  l.ranges[7] = std::numeric_limits<float>::quiet_NaN();
  l.ranges[8] = 0;
  l.ranges[9] = 9.0f;
  l.ranges[10] = std::numeric_limits<float>::infinity();
  rig.send(l);
  rig.periods(1);
  ASSERT_EQ(rig.scans.size(), 1u);
  const auto& s = rig.scans[0];
  EXPECT_EQ(s.header.source, "sick");
  EXPECT_EQ(s.header.sequence, 1);
  EXPECT_EQ(s.header.utime, 100000);
  EXPECT_EQ(s.laser_utime, 75000);  // the sweep's own stamp
  EXPECT_EQ(s.n, 361);
  EXPECT_EQ(s.angle_min, l.angle_min);
  EXPECT_EQ(s.angle_increment, l.angle_increment);
  EXPECT_EQ(s.range_max, 8.0f);
  EXPECT_EQ(s.n_invalid, 4);
  for (int i : {7, 8, 9, 10}) {
    EXPECT_EQ(s.valid[i], 0) << i;
    EXPECT_EQ(s.ranges[i], 0.0f) << i;
  }
  EXPECT_EQ(s.valid[0], 1);
  EXPECT_EQ(s.ranges[0], 2.5f);
  // The same sweep is not published twice.
  rig.periods(5);
  EXPECT_EQ(rig.scans.size(), 1u);
}

TEST(SickModule, ARefusedSweepIsCountedAndTheModuleGoesOn) {
  SickRig rig;
  rig.send(SickRig::sweep(2.0f, 360));  // the wrong size
  rig.periods(1);
  auto bad_angles = SickRig::sweep();
  bad_angles.angle_increment = std::numeric_limits<float>::quiet_NaN();
  rig.send(bad_angles);
  rig.periods(1);
  EXPECT_TRUE(rig.scans.empty());
  auto stats = rig.statistics();
  EXPECT_EQ(stats["refused"], 2);
  EXPECT_NE(stats["last_refusal"].get<std::string>().find("angles"), std::string::npos);
  rig.periods_with_sweeps(3);
  EXPECT_EQ(rig.scans.size(), 3u);
  EXPECT_EQ(rig.statistics()["sweeps"], 5);
}

TEST(SickModule, MalformedLaserMessagesDoNotCrashIt) {
  SickRig rig;
  // A hw_laser_t whose n is -1: lcm-gen's own decode throws on it.
  auto l = SickRig::sweep(1.0f, 2);
  l.n = 0;
  l.ranges.clear();
  std::vector<uint8_t> bytes = rt::encode(l);
  const size_t n_offset = 8 + 8 + 3 * 4;  // fingerprint, utime, three floats
  bytes[n_offset] = 0xff;
  bytes[n_offset + 1] = 0xff;
  hibre::hw_laser_t plain{};
  EXPECT_ANY_THROW(plain.decode(bytes.data(), 0, static_cast<int>(bytes.size())));
  EXPECT_FALSE(rt::decode(bytes.data(), bytes.size(), plain));  // the runtime's decode catches it
  rig.bus.publish(kDefaultLaserChannel, bytes.data(), bytes.size());
  // Truncated, and garbage.
  std::vector<uint8_t> good = rt::encode(SickRig::sweep());
  rig.bus.publish(kDefaultLaserChannel, good.data(), good.size() / 2);
  const uint8_t garbage[] = {1, 2, 3, 4, 5, 6, 7, 8, 9};
  rig.bus.publish(kDefaultLaserChannel, garbage, sizeof garbage);
  rig.client.spin(0);
  rig.periods(2);
  EXPECT_TRUE(rig.scans.empty());
  EXPECT_EQ(rig.module.status().undecodable, 3);
  rig.periods_with_sweeps(2);
  EXPECT_EQ(rig.scans.size(), 2u);
}

TEST(SickModule, StopAndStartSwitchPublishing) {
  SickRig rig;
  rig.periods_with_sweeps(2);
  ASSERT_EQ(rig.call("Stop", Empty{}).status, S::Done);
  rig.periods_with_sweeps(5);
  EXPECT_EQ(rig.scans.size(), 2u);
  EXPECT_FALSE(rig.statistics()["publishing"].get<bool>());
  ASSERT_EQ(rig.call("Start", Empty{}).status, S::Done);
  rig.periods(3);  // the sweeps that came while stopped are not published
  EXPECT_EQ(rig.scans.size(), 2u);
  rig.periods_with_sweeps(1);
  EXPECT_EQ(rig.scans.size(), 3u);
}

TEST(SickModule, SetRatePublishesAtMostAtThatRate) {
  SickRig rig;
  hibre::rate_t r{};
  for (double bad : {0.0, -5.0, 41.0, 1e-300, 9e-4, std::nan(""), std::numeric_limits<double>::infinity()}) {
    r.hz = bad;
    const auto reply = rig.call("SetRate", r);
    EXPECT_EQ(reply.exception, rt::exc::kInvalidArgument) << bad;
    // The service's own message, which shows the value as it came.
    EXPECT_NE(reply.message.find("hz must be"), std::string::npos) << reply.message;
  }
  r.hz = 1e-300;
  EXPECT_NE(rig.call("SetRate", r).message.find("got 1e-300"), std::string::npos);
  // Sweeps at 40 Hz for 2 s, published at most at each rate.
  const std::pair<double, int> cases[] = {{40, 80}, {20, 40}, {15, 27}, {10, 20}, {0.5, 1}};
  for (const auto& [hz, expected] : cases) {
    r.hz = hz;
    ASSERT_EQ(rig.call("SetRate", r).status, S::Done);
    rig.periods_with_sweeps(1);  // the rate in force from here on
    const size_t before = rig.scans.size();
    const int64_t t0 = rig.utime;
    rig.periods_with_sweeps(80);
    const auto published = static_cast<int>(rig.scans.size() - before);
    EXPECT_EQ(published, expected) << hz << " Hz";
    // At most: no two scans closer than 1 / hz.
    for (size_t i = before + 1; i < rig.scans.size(); ++i)
      EXPECT_GE(rig.scans[i].header.utime - rig.scans[i - 1].header.utime, 1e6 / hz - 1) << hz;
    EXPECT_LE(published, static_cast<int>(hz * (rig.utime - t0) * 1e-6) + 1);
  }
  rt::Reply p = rig.call("GetParameters", Empty{});
  hibre::text_t t{};
  ASSERT_TRUE(rt::decode(p.payload.data(), p.payload.size(), t));
  EXPECT_EQ(nlohmann::json::parse(t.text)["rate_hz"], 0.5);
}

TEST(SickModule, RangeLimitsAreParameters) {
  SickRig rig;
  ASSERT_EQ(rig.set("range_min", "0.5").status, S::Done);
  auto l = SickRig::sweep(3.0f);
  l.ranges[0] = 0.3f;
  rig.send(l);
  rig.periods(1);
  ASSERT_EQ(rig.scans.size(), 1u);
  EXPECT_EQ(rig.scans[0].valid[0], 0);
  EXPECT_EQ(rig.scans[0].n_invalid, 1);
  // A range_max below range_min: each value is fine alone, together they are
  // refused; the last good configuration stays and Statistics says why.
  ASSERT_EQ(rig.set("range_max", "0.4").status, S::Done);
  rig.send(l);
  rig.periods(1);
  ASSERT_EQ(rig.scans.size(), 2u);
  EXPECT_EQ(rig.scans[1].n_invalid, 1);
  EXPECT_NE(rig.statistics()["config_error"].get<std::string>().find("range_max"), std::string::npos);
  EXPECT_EQ(rig.set("beams", "-1").exception, rt::exc::kInvalidArgument);
}

TEST(SickModule, InterfaceAndPeriod) {
  SickRig rig;
  EXPECT_DOUBLE_EQ(rig.spec.period_s(), 0.025);
  const auto j = rig.spec.interface_json("sick");
  EXPECT_EQ(j["posters"][0]["channel"], "HIBRE/sick/scan");
  EXPECT_EQ(j["posters"][0]["type"], "hibre.scan_t");
}

}  // namespace
}  // namespace hibre::sick
